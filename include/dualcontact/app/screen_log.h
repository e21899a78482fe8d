#pragma once

/**
 * @file
 * @brief log.txt: a copy of everything the run prints (the screen and the
 * error stream), written as it goes, so a run watched by nobody leaves its
 * record next to its results.
 */

#include <fstream>
#include <iostream>
#include <memory>
#include <streambuf>
#include <string>

namespace dualcontact
{
  class ScreenLog
  {
  public:
    /** Copy std::cout and std::cerr into @p path from now on (rank 0 only); @p append for a resumed run. */
    explicit ScreenLog(const std::string &path, bool append = false);
    /** The streams print to the screen alone again. */
    ~ScreenLog();

    ScreenLog(const ScreenLog &)            = delete;
    ScreenLog &operator=(const ScreenLog &) = delete;

  private:
    /** A stream buffer writing to two others. */
    class Tee : public std::streambuf
    {
    public:
      Tee(std::streambuf *screen, std::streambuf *file)
        : screen(screen)
        , file(file)
      {}

    protected:
      int overflow(int c) override;
      std::streamsize xsputn(const char *s, std::streamsize n) override;
      int sync() override;

    private:
      std::streambuf *screen, *file;
    };

    std::ofstream         file;
    std::unique_ptr<Tee>  out_tee, err_tee;
    std::streambuf       *old_out = nullptr, *old_err = nullptr;
  };
} // namespace dualcontact
