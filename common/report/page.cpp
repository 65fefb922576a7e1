#include "report/page.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace usv::report {

std::string escape_html(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void make_directories(const std::string& path) {
  std::string partial;
  for (std::size_t i = 0; i <= path.size(); ++i) {
    if ((i == path.size() || path[i] == '/') && !partial.empty()) {
      if (::mkdir(partial.c_str(), 0755) != 0 && errno != EEXIST) {
        throw std::runtime_error("cannot create the directory " + partial + ": " +
                                 std::strerror(errno));
      }
    }
    if (i < path.size()) partial += path[i];
  }
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0 || !S_ISDIR(info.st_mode)) {
    throw std::runtime_error(path + " is not a directory");
  }
}

Page::Page(std::string title, std::string subtitle)
    : title_(std::move(title)), subtitle_(std::move(subtitle)) {}

void Page::heading(const std::string& text) { body_ += "<h2>" + escape_html(text) + "</h2>\n"; }

void Page::paragraph(const std::string& text) { body_ += "<p>" + escape_html(text) + "</p>\n"; }

void Page::table(const Table& table) {
  body_ += "<table>\n";
  if (!table.caption.empty()) body_ += "<caption>" + escape_html(table.caption) + "</caption>\n";
  body_ += "<thead><tr>";
  for (const std::string& h : table.header) body_ += "<th>" + escape_html(h) + "</th>";
  body_ += "</tr></thead>\n<tbody>\n";
  for (const auto& row : table.rows) {
    body_ += "<tr>";
    for (const std::string& cell : row) body_ += "<td>" + escape_html(cell) + "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</tbody></table>\n";
}

void Page::figure(const std::string& file, const std::string& caption) {
  figures_.push_back(file);
  body_ += "<figure><a href=\"" + escape_html(file) + "\"><img src=\"" + escape_html(file) +
           "\" alt=\"" + escape_html(caption) + "\"></a><figcaption>" + escape_html(caption) +
           "</figcaption></figure>\n";
}

void Page::omitted(const std::string& what, const std::string& why) {
  body_ += "<p class=\"omitted\"><strong>" + escape_html(what) +
           "</strong> omitted: " + escape_html(why) + "</p>\n";
}

std::string Page::html() const {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      // No favicon request: a page opened from disk must not ask for anything it lacks.
      "<link rel=\"icon\" href=\"data:,\">\n"
      "<title>" +
      escape_html(title_) +
      "</title>\n<style>\n"
      "body { font-family: Helvetica, Arial, sans-serif; margin: 24px auto; max-width: 1000px;"
      " color: #222; background: #fff; padding: 0 16px; }\n"
      "h1 { font-size: 24px; margin-bottom: 4px; }\n"
      ".subtitle { color: #555; margin-top: 0; }\n"
      "h2 { font-size: 19px; border-bottom: 1px solid #ccc; padding-bottom: 4px; margin-top: 32px; "
      "}\n"
      "table { border-collapse: collapse; margin: 12px 0; font-size: 14px; }\n"
      "caption { text-align: left; font-weight: bold; padding-bottom: 6px; }\n"
      "th, td { border: 1px solid #bbb; padding: 4px 10px; text-align: left; }\n"
      "th { background: #eef2f7; }\n"
      "tbody tr:nth-child(even) { background: #f8f8f8; }\n"
      "figure { margin: 16px 0 28px 0; }\n"
      "figure img { width: 100%; height: auto; border: 1px solid #ddd; }\n"
      "figcaption { font-size: 14px; color: #333; margin-top: 6px; }\n"
      ".omitted { background: #fff6e0; border-left: 4px solid #e0a000; padding: 8px 12px; }\n"
      "</style>\n</head>\n<body>\n<h1>" +
      escape_html(title_) + "</h1>\n";
  if (!subtitle_.empty()) out += "<p class=\"subtitle\">" + escape_html(subtitle_) + "</p>\n";
  out += body_;
  out += "</body>\n</html>\n";
  return out;
}

void Page::write(const std::string& path) const {
  std::ofstream out(path);
  out << html();
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace usv::report
