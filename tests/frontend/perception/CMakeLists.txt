# Perception: dictionary, camera model, image and frame input, log merge, OCR and tags (the
# last two on images made by eval/sign_images and eval/tag_images).
contextslam_add_test(perception_tests
  SOURCES
    camera_model_test.cc
    context_identifier_test.cc
    context_log_merge_test.cc
    frame_folder_test.cc
    image_io_test.cc
    tag_detector_test.cc
    text_reader_test.cc
    word_dictionary_test.cc
  LIBS contextslam::perception contextslam::eval_vision opencv_imgcodecs opencv_imgproc)
