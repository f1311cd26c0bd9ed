ag_add_core_library(util
  SOURCES logging.cc check.cc worker.cc clock.cc allocator.cc file_io.cc
  DEPS Threads::Threads)
