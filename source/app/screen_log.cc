#include <dualcontact/app/screen_log.h>

namespace dualcontact
{
  ScreenLog::ScreenLog(const std::string &path, const bool append)
    : file(path, append ? std::ios::app : std::ios::out)
  {
    if (!file)
      return; // no log is no reason to stop a run; the screen still has it all
    out_tee = std::make_unique<Tee>(std::cout.rdbuf(), file.rdbuf());
    err_tee = std::make_unique<Tee>(std::cerr.rdbuf(), file.rdbuf());
    old_out = std::cout.rdbuf(out_tee.get());
    old_err = std::cerr.rdbuf(err_tee.get());
  }

  ScreenLog::~ScreenLog()
  {
    if (old_out)
      {
        std::cout.flush();
        std::cerr.flush();
        std::cout.rdbuf(old_out);
        std::cerr.rdbuf(old_err);
      }
  }

  int ScreenLog::Tee::overflow(const int c)
  {
    if (c == traits_type::eof())
      return traits_type::not_eof(c);
    screen->sputc(static_cast<char>(c));
    file->sputc(static_cast<char>(c)); // a full disk loses log lines, not the run
    return c;
  }

  std::streamsize ScreenLog::Tee::xsputn(const char *s, const std::streamsize n)
  {
    file->sputn(s, n);
    return screen->sputn(s, n);
  }

  int ScreenLog::Tee::sync()
  {
    file->pubsync();
    return screen->pubsync();
  }
} // namespace dualcontact
