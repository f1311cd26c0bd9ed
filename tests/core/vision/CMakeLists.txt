ag_add_gtest(core/vision/zdf_test SOURCES zdf_test.cc DEPS ag_core_vision ag_core_sim)
