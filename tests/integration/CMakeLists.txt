# Tests that run whole pipelines on simulated data (eval/ simulator): `slow`.
contextslam_add_test(rbpf_simulated_test SOURCES rbpf_simulated_test.cc
  LIBS contextslam::mapping contextslam::eval LABELS slow)
contextslam_add_test(fusion_simulated_test SOURCES fusion_simulated_test.cc
  LIBS contextslam::backend contextslam::eval LABELS slow)
