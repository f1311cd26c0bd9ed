ag_add_core_library(util
  SOURCES logging.cc check.cc worker.cc clock.cc allocator.cc file_io.cc strict_number.cc bounded_text.cc image_file.cc yaml_subset.cc running_stats.cc resource_dir.cc
  DEPS Threads::Threads opencv_core opencv_imgcodecs)
