foreach(name logging check worker queues clock)
  ag_add_gtest(core/util/${name}_test SOURCES ${name}_test.cc DEPS ag_core_util)
endforeach()
