ag_add_core_library(util
  SOURCES logging.cc check.cc worker.cc clock.cc
  DEPS Threads::Threads)
