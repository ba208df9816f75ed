#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "frontend/input_error.h"
#include "frontend/perception/text_preprocessing.h"

namespace tesseract {
class TessBaseAPI;
}

namespace contextslam::frontend::perception {

// One word as the OCR engine read it, in the pixels of the image given to TextReader::Read.
struct WordReading {
  std::string text;         // UTF-8, as read
  double confidence = 0.0;  // 0..1
  cv::Rect box;             // x, y, width, height
};

// A line of words as the engine grouped them (a sign's entry such as "ICE CREAM").
struct TextLineReading {
  std::vector<WordReading> words;
  std::string Text() const;   // the words joined by single spaces
  cv::Rect Box() const;       // the union of the words' boxes
  double Confidence() const;  // the lowest of the words'
};

struct TextReaderOptions {
  // The folder that holds eng.traineddata. Empty: TESSDATA_PREFIX when set, else the path the
  // Debian package installs (tesseract-ocr-eng). Nothing is downloaded.
  std::string tessdata_dir;
  std::string language = "eng";
  // Tesseract page segmentation mode; 11 (sparse text) finds words scattered over a scene
  // rather than looking for paragraphs.
  int page_segmentation_mode = 11;
  // When not empty, the only characters the engine may output (signs are capitals and digits).
  std::string character_whitelist;
  // Words read with less confidence are dropped.
  double min_confidence = 0.0;
  // A second look: a line read with less confidence than this (its lowest word's), and at
  // least 'reread_min_height_px' high (camera image pixels), is read again on its own, cut out
  // of the binary image with the low-confidence lines it touches and a margin of a quarter of
  // its height, as one block of text (mode 6). In a whole scene, Tesseract's layout analysis
  // joins a word to the specks of a sign's edge or splits it in pieces; alone, the same ink
  // reads cleanly. The second reading is returned beside the first. 0 turns it off.
  double reread_below_confidence = 0.6;
  int reread_min_height_px = 10;
  TextPreprocessingOptions preprocessing;
};

// Reads text in camera images with Tesseract (LSTM engine) after OpenCV preprocessing
// (text_preprocessing.h): every polarity's binary image is read and the lines of all are
// returned, mapped back to the original image's pixels. Not thread-safe: one per thread.
class TextReader {
 public:
  // Loads the language model; the error names the folder searched and what to install.
  static Result<std::unique_ptr<TextReader>> Create(const TextReaderOptions& options);
  ~TextReader();
  TextReader(const TextReader&) = delete;
  TextReader& operator=(const TextReader&) = delete;

  // The lines read in 'image' (8-bit BGR or grey), polarity by polarity.
  std::vector<TextLineReading> Read(const cv::Mat& image);

 private:
  explicit TextReader(const TextReaderOptions& options);
  std::vector<TextLineReading> ReadBinary(const PreprocessedImage& image);
  // Recognises what is in 'api_''s image (its rectangle when set) in mode 'mode', appending
  // the lines to 'lines' in the original image's pixels.
  void Recognise(int mode, double to_original, std::vector<TextLineReading>* lines);

  TextReaderOptions options_;
  std::unique_ptr<tesseract::TessBaseAPI> api_;
};

}  // namespace contextslam::frontend::perception
