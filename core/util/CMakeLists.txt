ag_add_core_library(util
  SOURCES logging.cc check.cc worker.cc clock.cc allocator.cc
  DEPS Threads::Threads)
