#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/input_error.h"

namespace contextslam::frontend::perception {

struct WordDictionaryOptions {
  // A reading within this many edits (Levenshtein) of an entry is that entry.
  int max_distance = 1;
  // Readings shorter than this must match exactly: one edit away from a three-letter word
  // ("TEA") lies most short noise ("TEN", "SEA").
  int min_length_for_edits = 4;
};

// An entry a reading stands for, and how many edits away the reading was.
struct DictionaryMatch {
  std::string entry;
  int distance = 0;
};

// The words (or short phrases) a camera may read, Section 3.2 of the paper: OCR output is kept
// only when it matches an entry, and is then replaced by the entry's spelling.
class WordDictionary {
 public:
  explicit WordDictionary(std::vector<std::string> entries, WordDictionaryOptions options = {});

  // The entry 'reading' stands for: the one entry within options.max_distance edits of it,
  // ignoring case and spaces, preferring an exact match. Empty when none is, or when two entries are
  // equally close (the reading is ambiguous).
  std::optional<std::string> Match(std::string_view reading) const;
  // The same with the edit distance.
  std::optional<DictionaryMatch> Find(std::string_view reading) const;

  const std::vector<std::string>& entries() const { return entries_; }

 private:
  std::vector<std::string> entries_;
  std::vector<std::string> folded_;  // entries_ in upper case without spaces
  WordDictionaryOptions options_;
};

// Levenshtein distance between 'a' and 'b' (insertions, deletions, substitutions).
int EditDistance(std::string_view a, std::string_view b);

// Reads a dictionary file: one entry per line, surrounding white space trimmed, blank lines
// and lines starting with '#' skipped. Errors: missing file, binary data, no entries.
Result<WordDictionary> ReadWordDictionary(const std::string& path, WordDictionaryOptions options = {});

}  // namespace contextslam::frontend::perception
