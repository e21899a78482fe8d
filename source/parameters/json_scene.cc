#include <dualcontact/base/input_error.h>
#include <dualcontact/parameters/json_scene.h>

#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

namespace dualcontact
{
  namespace
  {
    /** The keys of the object --print-parameters json writes for one entry. */
    const std::set<std::string> &described_entry_keys()
    {
      static const std::set<std::string> keys = {"value", "default_value", "documentation",
                                                 "pattern", "pattern_description", "actions"};
      return keys;
    }

    /** A recursive-descent reader over the whole text, counting lines. */
    class Reader
    {
    public:
      Reader(const std::string &file, std::string text)
        : file(file)
        , text(std::move(text))
      {}

      std::vector<JsonEntry> entries()
      {
        skip_space();
        expect('{', "the scene must be one JSON object");
        read_object_members("");
        skip_space();
        if (at < text.size())
          fail("text after the scene's closing '}'");
        return found;
      }

    private:
      const std::string      file;
      const std::string      text;
      std::size_t            at   = 0;
      unsigned int           line = 1;
      std::vector<JsonEntry> found;

      [[noreturn]] void fail(const std::string &problem) const
      {
        throw InputError(file + ":" + std::to_string(line) + ": not valid JSON: " + problem);
      }

      void skip_space()
      {
        while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at])))
          line += text[at++] == '\n';
      }

      void expect(const char c, const std::string &problem)
      {
        skip_space();
        if (at >= text.size() || text[at] != c)
          fail(problem);
        ++at;
      }

      bool next_is(const char c)
      {
        skip_space();
        return at < text.size() && text[at] == c;
      }

      std::string read_string()
      {
        expect('"', "expected a quoted name or value");
        std::string s;
        while (at < text.size() && text[at] != '"')
          {
            if (text[at] == '\n')
              fail("a string runs past the end of its line");
            if (text[at] == '\\' && at + 1 < text.size())
              {
                const char e = text[++at];
                if (e == 'u')
                  s += read_unicode_escape();
                else
                  s += e == 'n' ? '\n' : e == 't' ? '\t' : e == 'r' ? '\r' : e == 'b' ? '\b' :
                       e == 'f' ? '\f' : e;
              }
            else
              s += text[at];
            ++at;
          }
        if (at >= text.size())
          fail("a string is not closed");
        ++at;
        return s;
      }

      /** Four hex digits after "\\u" (the 'u' at @p at), as UTF-8; a surrogate pair joined. */
      std::string read_unicode_escape()
      {
        const auto hex4 = [&]() {
          if (at + 4 >= text.size())
            fail("a \\u escape needs four hexadecimal digits");
          unsigned int code = 0;
          for (int i = 1; i <= 4; ++i)
            {
              const char c = text[at + i];
              if (!std::isxdigit(static_cast<unsigned char>(c)))
                fail("a \\u escape needs four hexadecimal digits");
              code = 16 * code + (std::isdigit(static_cast<unsigned char>(c)) ? c - '0' :
                                                                                 std::tolower(c) - 'a' + 10);
            }
          at += 4;
          return code;
        };
        unsigned int code = hex4();
        if (code >= 0xD800 && code < 0xDC00)
          {
            if (at + 2 >= text.size() || text[at + 1] != '\\' || text[at + 2] != 'u')
              fail("a \\u escape of a high surrogate must be followed by its low one");
            at += 2;
            const unsigned int low = hex4();
            if (low < 0xDC00 || low >= 0xE000)
              fail("a \\u escape of a high surrogate must be followed by its low one");
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          }
        else if (code >= 0xDC00 && code < 0xE000)
          fail("a lone low surrogate in a \\u escape");
        std::string utf8;
        if (code < 0x80)
          utf8 += char(code);
        else if (code < 0x800)
          utf8 += {char(0xC0 | (code >> 6)), char(0x80 | (code & 0x3F))};
        else if (code < 0x10000)
          utf8 += {char(0xE0 | (code >> 12)), char(0x80 | ((code >> 6) & 0x3F)), char(0x80 | (code & 0x3F))};
        else
          utf8 += {char(0xF0 | (code >> 18)), char(0x80 | ((code >> 12) & 0x3F)),
                   char(0x80 | ((code >> 6) & 0x3F)), char(0x80 | (code & 0x3F))};
        return utf8;
      }

      /** A number, true, false or null, as written. */
      std::string read_bare_value()
      {
        skip_space();
        const std::size_t begin = at;
        while (at < text.size() && (std::isalnum(static_cast<unsigned char>(text[at])) ||
                                    text[at] == '.' || text[at] == '-' || text[at] == '+'))
          ++at;
        if (at == begin)
          fail("expected a value");
        return text.substr(begin, at - begin);
      }

      /** The members of an object whose '{' was just read, under @p prefix. */
      void read_object_members(const std::string &prefix)
      {
        if (next_is('}'))
          {
            ++at;
            return;
          }
        do
          {
            skip_space();
            const unsigned int key_line = line;
            const std::string  key      = read_string();
            expect(':', "expected ':' after \"" + key + "\"");
            const std::string path = prefix.empty() ? key : prefix + "/" + key;
            if (next_is('{'))
              {
                ++at;
                read_member_object(path, key_line);
              }
            else if (next_is('['))
              fail("\"" + key + "\" is a list; an entry's value is one string");
            else
              found.push_back({path, next_is('"') ? read_string() : read_bare_value(), key_line});
          }
        while (next_is(',') && (++at, true));
        expect('}', "expected ',' or '}'");
      }

      /**
       * An object under @p path: a subsection, or one entry described the
       * way --print-parameters json writes it (its value under "value").
       */
      void read_member_object(const std::string &path, const unsigned int key_line)
      {
        const std::size_t first = found.size();
        read_object_members(path);
        bool        described = found.size() > first;
        std::string value;
        bool        has_value = false;
        for (std::size_t i = first; i < found.size() && described; ++i)
          {
            const std::string key = found[i].path.substr(path.size() + 1);
            described             = described_entry_keys().count(key) > 0;
            if (key == "value")
              value = found[i].value, has_value = true;
          }
        if (described && has_value)
          {
            found.resize(first);
            found.push_back({path, value, key_line});
          }
      }
    };
  } // namespace

  bool is_json_scene(const std::string &file)
  {
    return file.size() >= 5 && file.compare(file.size() - 5, 5, ".json") == 0;
  }

  std::string scene_text(const std::string &file)
  {
    std::ifstream      in(file);
    std::ostringstream text;
    text << in.rdbuf();
    std::string content = text.str();
    if (content.rfind("\xEF\xBB\xBF", 0) == 0)
      content.erase(0, 3);
    return content;
  }

  std::vector<JsonEntry> read_json_entries(const std::string &file)
  {
    return Reader(file, scene_text(file)).entries();
  }
} // namespace dualcontact
