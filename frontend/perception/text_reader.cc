#include "frontend/perception/text_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <allheaders.h>  // Leptonica
#include <tesseract/baseapi.h>
#include <tesseract/resultiterator.h>

namespace contextslam::frontend::perception {
namespace {

// Where Debian's tesseract-ocr-eng puts the models (Tesseract 5; 4 on older releases).
constexpr const char* kDebianTessdataDirs[] = {"/usr/share/tesseract-ocr/5/tessdata",
                                               "/usr/share/tesseract-ocr/4.00/tessdata"};

std::string FindTessdata(const TextReaderOptions& options) {
  if (!options.tessdata_dir.empty()) return options.tessdata_dir;
  if (const char* prefix = std::getenv("TESSDATA_PREFIX"); prefix != nullptr && *prefix != '\0') return prefix;
  for (const char* dir : kDebianTessdataDirs) {
    if (std::filesystem::exists(std::filesystem::path(dir) / (options.language + ".traineddata"))) return dir;
  }
  return kDebianTessdataDirs[0];
}

}  // namespace

std::string TextLineReading::Text() const {
  std::string text;
  for (const WordReading& word : words) text += (text.empty() ? "" : " ") + word.text;
  return text;
}

cv::Rect TextLineReading::Box() const {
  cv::Rect box;
  for (const WordReading& word : words) box = box.empty() ? word.box : (box | word.box);
  return box;
}

double TextLineReading::Confidence() const {
  double lowest = 1.0;
  for (const WordReading& word : words) lowest = std::min(lowest, word.confidence);
  return lowest;
}

TextReader::TextReader(const TextReaderOptions& options)
    : options_(options), api_(std::make_unique<tesseract::TessBaseAPI>()) {}

TextReader::~TextReader() { api_->End(); }

Result<std::unique_ptr<TextReader>> TextReader::Create(const TextReaderOptions& options) {
  std::unique_ptr<TextReader> reader(new TextReader(options));
  const std::string tessdata = FindTessdata(options);
  const std::string model = (std::filesystem::path(tessdata) / (options.language + ".traineddata")).string();
  if (!std::filesystem::exists(model)) {
    return InputError{model, 0,
                      "no Tesseract model: install the Debian package 'tesseract-ocr-" + options.language +
                          "' or set TESSDATA_PREFIX to the folder that holds it"};
  }
  // Tesseract's progress notes and Leptonica's about boxes it clips would go to stderr on
  // every image; neither is a fault of the input. (Leptonica's threshold is process-wide.)
  reader->api_->SetVariable("debug_file", "/dev/null");
  setMsgSeverity(L_SEVERITY_NONE);
  if (reader->api_->Init(tessdata.c_str(), options.language.c_str(), tesseract::OEM_LSTM_ONLY) != 0) {
    return InputError{model, 0, "Tesseract could not load this model"};
  }
  reader->api_->SetPageSegMode(static_cast<tesseract::PageSegMode>(options.page_segmentation_mode));
  if (!options.character_whitelist.empty()) {
    reader->api_->SetVariable("tessedit_char_whitelist", options.character_whitelist.c_str());
  }
  return reader;
}

std::vector<TextLineReading> TextReader::Read(const cv::Mat& image) {
  std::vector<TextLineReading> lines;
  for (const PreprocessedImage& binary : PreprocessForText(image, options_.preprocessing)) {
    std::vector<TextLineReading> read = ReadBinary(binary);
    lines.insert(lines.end(), std::make_move_iterator(read.begin()), std::make_move_iterator(read.end()));
  }
  return lines;
}

namespace {

// The rectangles (binary image pixels) to read again: the boxes of the lines read with low
// confidence, each widened by a quarter of its height on every side, merged where they overlap.
std::vector<cv::Rect> RereadRegions(const std::vector<TextLineReading>& lines, const TextReaderOptions& options,
                                    double scale, cv::Size image_size) {
  std::vector<cv::Rect> regions;
  for (const TextLineReading& line : lines) {
    const cv::Rect box = line.Box();
    if (line.Confidence() >= options.reread_below_confidence || box.height < options.reread_min_height_px) continue;
    const int margin = static_cast<int>(std::ceil(0.25 * box.height * scale));
    cv::Rect region(static_cast<int>(box.x * scale) - margin, static_cast<int>(box.y * scale) - margin,
                    static_cast<int>(box.width * scale) + 2 * margin,
                    static_cast<int>(box.height * scale) + 2 * margin);
    regions.push_back(region & cv::Rect(cv::Point(0, 0), image_size));
  }
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < regions.size() && !merged; ++i) {
      for (std::size_t j = i + 1; j < regions.size(); ++j) {
        if ((regions[i] & regions[j]).empty()) continue;
        regions[i] |= regions[j];
        regions.erase(regions.begin() + static_cast<std::ptrdiff_t>(j));
        merged = true;
        break;
      }
    }
  }
  return regions;
}

}  // namespace

std::vector<TextLineReading> TextReader::ReadBinary(const PreprocessedImage& image) {
  const cv::Mat& binary = image.binary;
  api_->SetImage(binary.data, binary.cols, binary.rows, 1, static_cast<int>(binary.step));
  api_->SetSourceResolution(300);  // the signs are scaled for it; stops Tesseract guessing
  const double to_original = 1.0 / image.scale;
  std::vector<TextLineReading> lines;
  Recognise(options_.page_segmentation_mode, to_original, &lines);
  if (options_.reread_below_confidence > 0.0) {
    for (const cv::Rect& region : RereadRegions(lines, options_, image.scale, binary.size())) {
      api_->SetRectangle(region.x, region.y, region.width, region.height);
      Recognise(tesseract::PSM_SINGLE_BLOCK, to_original, &lines);
    }
  }
  api_->Clear();
  return lines;
}

void TextReader::Recognise(int mode, double to_original, std::vector<TextLineReading>* lines) {
  api_->SetPageSegMode(static_cast<tesseract::PageSegMode>(mode));
  if (api_->Recognize(nullptr) != 0) return;
  std::unique_ptr<tesseract::ResultIterator> it(api_->GetIterator());
  if (!it) return;
  bool new_line = true;
  do {
    new_line = new_line || it->IsAtBeginningOf(tesseract::RIL_TEXTLINE);
    if (it->Empty(tesseract::RIL_WORD)) continue;
    std::unique_ptr<char[]> text(it->GetUTF8Text(tesseract::RIL_WORD));
    int left = 0, top = 0, right = 0, bottom = 0;
    if (!text || !it->BoundingBox(tesseract::RIL_WORD, &left, &top, &right, &bottom)) continue;
    WordReading word;
    word.text = text.get();
    word.confidence = it->Confidence(tesseract::RIL_WORD) / 100.0;
    const int x0 = static_cast<int>(std::floor(left * to_original));
    const int y0 = static_cast<int>(std::floor(top * to_original));
    const int x1 = static_cast<int>(std::ceil(right * to_original));
    const int y1 = static_cast<int>(std::ceil(bottom * to_original));
    word.box = cv::Rect(x0, y0, std::max(1, x1 - x0), std::max(1, y1 - y0));
    if (word.text.empty() || word.confidence < options_.min_confidence) continue;
    if (new_line) lines->emplace_back();
    new_line = false;
    lines->back().words.push_back(std::move(word));
  } while (it->Next(tesseract::RIL_WORD));
}

}  // namespace contextslam::frontend::perception
