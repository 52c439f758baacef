// SPDX-License-Identifier: LGPL-2.1-or-later
/**
 * @file input_errors.cc
 * @brief Entry-to-line map and formatting of ParameterHandler messages.
 */
#include "app/input_errors.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

namespace fsi::app
{
  std::string
  one_line(const std::string &text)
  {
    std::string out;
    bool        blank = false;
    for (const char c : text)
      {
        if (std::isspace(static_cast<unsigned char>(c)))
          blank = !out.empty();
        else
          {
            if (blank)
              out += ' ';
            blank = false;
            out += c;
          }
      }
    return out;
  }



  void
  for_each_entry(std::istream                                                             &in,
                 const std::function<void(const std::string &, const std::string &, int)> &entry)
  {
    std::vector<std::string> path;
    std::string              line;
    int                      number = 0;
    while (std::getline(in, line))
      {
        ++number;
        const auto hash = line.find('#');
        if (hash != std::string::npos)
          line.resize(hash);
        const std::string l = one_line(line);
        if (l.rfind("subsection ", 0) == 0)
          path.push_back(one_line(l.substr(11)));
        else if (l == "end" && !path.empty())
          path.pop_back();
        else if (l.rfind("set ", 0) == 0)
          {
            const auto eq = l.find('=');
            if (eq == std::string::npos)
              continue;
            std::string full;
            for (const auto &p : path)
              full += p + "/";
            entry(full + one_line(l.substr(4, eq - 4)), one_line(l.substr(eq + 1)), number);
          }
      }
  }



  void
  EntryLocations::scan(const std::string &file)
  {
    file_name = file;
    std::ifstream in(file);
    if (!in)
      return;
    for_each_entry(in, [&](const std::string &path, const std::string &, const int number) {
      // ParameterHandler would keep the last one silently.
      const auto [it, added] = lines.emplace(path, number);
      if (!added)
        throw LocatedInputError(file + ":" + std::to_string(number) + ": " + path +
                                " is set twice (first on line " + std::to_string(it->second) + ")");
    });
  }



  void
  EntryLocations::set_override(const std::string &path, const std::string &text)
  {
    overrides[path] = text;
  }



  std::string
  EntryLocations::where(const std::string &path) const
  {
    const auto o = overrides.find(path);
    if (o != overrides.end())
      return o->second.rfind("--", 0) == 0 ? o->second + ": " : "--set '" + o->second + "': ";
    const auto it = lines.find(path);
    if (it != lines.end())
      return file_name + ":" + std::to_string(it->second) + ": ";
    return file_name + ": ";
  }



  std::string
  format_parameter_handler_message(const std::string &text, const std::string &fallback_file)
  {
    const std::string       flat = one_line(text);
    static const std::regex pattern_error(
      R"(Line <(\d+)> of file <([^>]*)>: The entry value (.*) for the entry named (.*) does not match the given pattern: (.*))");
    static const std::regex located(R"(Line <(\d+)> of file <([^>]*)>?:? ?(.*))");
    static const std::regex no_subsection(
      R"(Line <(\d+)> of file <(.+?): There is no such subsection to be entered: (.*))");
    std::smatch m;
    if (std::regex_search(flat, m, no_subsection))
      {
        std::string path = m[3].str();
        for (char &c : path)
          if (c == '.')
            c = '/';
        return m[2].str() + ":" + m[1].str() + ": there is no subsection '" + path +
               "' (see fsi --print-parameters for the declared sections)";
      }
    if (std::regex_search(flat, m, pattern_error))
      return m[2].str() + ":" + m[1].str() + ": entry '" + m[4].str() + "': the value '" +
             m[3].str() + "' does not match the allowed pattern " + m[5].str();
    if (std::regex_search(flat, m, located))
      {
        // A line that is not a statement: quote it (shortened, and not at
        // all if it is not printable text, e.g. a binary file).
        static const std::regex unparsed(R"(The line <(.*)> could not be parsed.*)");
        std::smatch             u;
        const std::string       rest = m[3].str();
        if (std::regex_match(rest, u, unparsed))
          {
            std::string line = u[1].str();
            const bool  text = std::all_of(line.begin(), line.end(), [](const char c) {
              return c == '\t' || (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f);
            });
            if (!text)
              return m[2].str() + ":" + m[1].str() +
                     ": the line is not text (is this a parameter file?)";
            if (line.size() > 60)
              line = line.substr(0, 57) + "...";
            return m[2].str() + ":" + m[1].str() + ": '" + line +
                   "' is not a 'set', 'subsection', 'end' or 'include' statement";
          }
        return m[2].str() + ":" + m[1].str() + ": " + rest;
      }
    return fallback_file + ": " + flat;
  }
} // namespace fsi::app
