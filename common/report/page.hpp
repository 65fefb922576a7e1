#pragma once
// The report page: a self-contained index.html (inline style, no scripts, nothing fetched from
// the network) with tables, figures (SVG files next to it) and notes for what is missing.
#include <string>
#include <vector>

namespace usv::report {

std::string escape_html(const std::string& text);

/// Creates a directory and its parents (mkdir -p); throws std::runtime_error naming it.
void make_directories(const std::string& path);

struct Table {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

class Page {
 public:
  explicit Page(std::string title, std::string subtitle = "");
  void heading(const std::string& text);
  void paragraph(const std::string& text);
  void table(const Table& table);
  /// A figure file (relative to the page) with its caption.
  void figure(const std::string& file, const std::string& caption);
  /// A figure that could not be drawn, and why.
  void omitted(const std::string& what, const std::string& why);
  std::string html() const;
  /// Writes the page; throws std::runtime_error when it cannot.
  void write(const std::string& path) const;
  /// The figure files on the page, in order.
  const std::vector<std::string>& figures() const { return figures_; }

 private:
  std::string title_;
  std::string subtitle_;
  std::string body_;
  std::vector<std::string> figures_;
};

}  // namespace usv::report
