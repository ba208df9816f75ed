#pragma once

#include <cstddef>
#include <string_view>

namespace contextslam::frontend {

// Walks the lines of a text held in memory, counting them from 1 for error messages. The lines
// are views into the text, without their '\n'. A '\r' not followed by '\n' ends a line too
// (old Mac line ends), so that such a file is not read as one line; with "\r\n" the '\r' stays
// in the line, for the parsers to strip.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}

  // The next line into '*line'; false at the end of the text.
  bool Next(std::string_view* line) {
    if (start_ >= text_.size()) return false;
    std::size_t end = text_.find_first_of("\r\n", start_);
    if (end != std::string_view::npos && text_[end] == '\r' && end + 1 < text_.size() && text_[end + 1] == '\n') {
      ++end;  // "\r\n": the line keeps its '\r'
    }
    if (end == std::string_view::npos) end = text_.size();
    *line = text_.substr(start_, end - start_);
    start_ = end + 1;
    ++line_number_;
    return true;
  }

  // The 1-based number of the line Next() gave last (0 before the first).
  std::size_t line_number() const { return line_number_; }

 private:
  std::string_view text_;
  std::size_t start_ = 0;
  std::size_t line_number_ = 0;
};

}  // namespace contextslam::frontend
