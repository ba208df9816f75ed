#include "frontend/perception/word_dictionary.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <sstream>

#include "frontend/file_io.h"

namespace contextslam::frontend::perception {
namespace {

// Upper case without spaces: OCR often drops or adds the space of a phrase ("ICECREAM").
std::string Fold(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c != ' ') out += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return out;
}

std::string Trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

}  // namespace

int EditDistance(std::string_view a, std::string_view b) {
  std::vector<int> previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

WordDictionary::WordDictionary(std::vector<std::string> entries, WordDictionaryOptions options)
    : entries_(std::move(entries)), options_(options) {
  for (const std::string& entry : entries_) folded_.push_back(Fold(entry));
}

std::optional<std::string> WordDictionary::Match(std::string_view reading) const {
  auto found = Find(reading);
  if (!found) return std::nullopt;
  return std::move(found->entry);
}

std::optional<DictionaryMatch> WordDictionary::Find(std::string_view reading) const {
  const std::string folded = Fold(reading);
  if (folded.empty()) return std::nullopt;
  const int allowed = static_cast<int>(folded.size()) >= options_.min_length_for_edits ? options_.max_distance : 0;
  int best = std::numeric_limits<int>::max();
  int best_count = 0;
  std::size_t best_index = 0;
  for (std::size_t i = 0; i < folded_.size(); ++i) {
    const int distance = EditDistance(folded, folded_[i]);
    if (distance < best) {
      best = distance, best_count = 1, best_index = i;
    } else if (distance == best) {
      ++best_count;
    }
  }
  if (best > allowed || best_count != 1) return std::nullopt;
  return DictionaryMatch{entries_[best_index], best};
}

Result<WordDictionary> ReadWordDictionary(const std::string& path, WordDictionaryOptions options) {
  auto content = ReadWholeFile(path);
  if (!content) return content.error();
  if (content.value().find('\0') != std::string::npos) return InputError{path, 0, "not a text file"};
  std::vector<std::string> entries;
  std::istringstream lines(content.value());
  for (std::string line; std::getline(lines, line);) {
    line = Trim(line);
    if (line.empty() || line[0] == '#') continue;
    entries.push_back(line);
  }
  if (entries.empty()) return InputError{path, 0, "the dictionary holds no entries (one word or phrase per line)"};
  return WordDictionary(std::move(entries), options);
}

}  // namespace contextslam::frontend::perception
