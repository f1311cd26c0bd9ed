#include "core/util/yaml_subset.h"

#include <string>

#include <gtest/gtest.h>

#include "core/util/check.h"

namespace ag {
namespace {

TEST(YamlSubsetTest, WhatOpenCvWritesPasses) {
  CheckYamlSubset(
      "%YAML:1.0\n---\nmodel: activegaze_zoom_camera\nzoom_max: 9.5000000000000000e+00\n"
      "k1: -2.6e-01\nx: -.5\n"
      "k1_zoom: []\ncalibration_time: \"Thu 17 Dec\"\ncamera_matrix: !!opencv-matrix\n"
      "   rows: 3\n   cols: 3\n   dt: d\n   data: [ 5.3591573396163199e+02, 0., 3.4228315473308373e+02,\n"
      "       0., 1., -2.5e-01 ]\nfeatures:\n   -\n      name: right_eye_outer\n"
      "      position_m: [ -3.4e-02, 1.0e-02, 0. ]\n      patch: alice_right_eye_outer.png\n"
      "   - { name: x, v: [ 1, 2 ] }\n# a comment\n\n",
      "f.yml", "camera file");
}

// The inputs on which OpenCV 4.6's own YAML parser hung or threw std::length_error (found by
// fuzz/fuzz_camera_yaml, fuzz_face_model and fuzz_skin_chart): refused before it sees them.
TEST(YamlSubsetTest, TheRootMayBeIndentedIfEveryLineKeepsUpWithIt) {
  EXPECT_NO_THROW(CheckYamlSubset("%YAML:1.0\n---\n  a: 1\n  b:\n    - 2\n", "f.yml", "file"));
  try {
    CheckYamlSubset("%YAML:1.0\n---\n  a: 1\nb: 2\n", "f.yml", "file");
    ADD_FAILURE();
  } catch (const CheckError& e) {
    EXPECT_NE(std::string(e.what()).find("line 4: file has a line indented less than the "
                                         "file's first"),
              std::string::npos)
        << e.what();
  }
}

TEST(YamlSubsetTest, ANewDocumentAfterTheEndPasses) {
  EXPECT_NO_THROW(CheckYamlSubset("%YAML:1.0\n---\na: 1\n...\n---\nb: 2\n", "f.yml", "file"));
  EXPECT_NO_THROW(CheckYamlSubset("%YAML:1.0\n---\na: 1\n...\n\n# done\n", "f.yml", "file"));
}

TEST(YamlSubsetTest, TheInputsThatBrokeOpenCvAreRefused) {
  for (const char* bad : {
           "%YAML:1.\n r:3\n :",         // std::length_error
           "%YAML:1.\n m:]\n :",         // std::length_error
           "%YAML:1.\n t:d\n :",         // std::length_error
           "%YAML:1.0\n -a\nb\n-",       // a hang
           "%YAML:1.\n -\xf6\n\xff\n-",  // a hang
           "%YAML:1.0\n - 1\n- \n- 2\n",  // a hang that passed the first version of the check
           "%YAML:1.0\n---\n...\n-",       // a hang (fuzz_head_yaml): content after "..."
           "%YAML:1.0\n---\na: [1]\n...\n#x\n- 1\n",
           "%YAML:1.0\n---\n  ight: aaaa\n- a\n- b",  // a hang (fuzz_head_yaml): below the root
           "%YAML:1.0\n---\n#eA\n  ight: \xff\xff\xff\xff\n- X-se.0\n- VIS-o",
           "%YAML:1.0\n---\n  a: 1\n---\n- x\n- y\n",  // the same across a new document
           // Hangs (fuzz_face_model, fuzz_head_kinematics): a later document's root an indented
           // sequence. Every document's root must be a map, as OpenCV writes it.
           "%YAML:1.0\n---\n  - a1.b%YAML:1.0\n---\n  - a1.b",
           "%YAML:1.0\n---\n  a: 1\n---\n  - a\n",
           "%YAML:1.0\n---\n   - a\n   - b\n---\n   - c\n",
           "%YAML:1.0\n---\n- a\n",
           "%YAML:1.0\n---\nm: !!opencv-matrix\n   rows: 20000\n   cols: 20000\n   dt: d\n",
           "%YAML:1.0\n---\nm: !!opencv-matrix\n   rows: 3\n   cols: x\n   dt: d\n",
           "a: [ 1, 2\n",         // never closed
           "a: [ 1, 2 }\n",       // unmatched
           "a:\tb\n",             // a tab
           "a: &anchor b\n",      // anchors and aliases
           "a: *alias\n",
           "a: |\n  block\n",     // block scalars
           "? complex key\n",
           "a: b: c\n",
           "<?xml version=\"1.0\"?>\n<opencv_storage/>\n",
       }) {
    EXPECT_THROW(CheckYamlSubset(bad, "f.yml", "camera file"), CheckError) << bad;
  }
  try {
    CheckYamlSubset("%YAML:1.0\nb\n", "cam.yml", "camera file");
    ADD_FAILURE();
  } catch (const CheckError& e) {
    EXPECT_NE(std::string(e.what()).find("cam.yml: line 2: camera file has a key without ':'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ag
