foreach(name logging check worker queues clock strict_number bounded_text image_file file_io yaml_subset running_stats resource_dir)
  ag_add_gtest(core/util/${name}_test SOURCES ${name}_test.cc DEPS ag_core_util)
endforeach()
