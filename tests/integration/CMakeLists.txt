# Tests that run whole pipelines on simulated data (eval/ simulator).
contextslam_add_test(rbpf_simulated_test SOURCES rbpf_simulated_test.cc LIBS contextslam::mapping contextslam::eval)
