// Bad JSON scenes: syntax (line and column), types, missing and unknown fields, cameras, numbers.
#include <gtest/gtest.h>

#include "badinput/bad_input_support.h"

namespace rastray::test {
namespace {

const std::string kSphere = R"("spheres": [{"center": [0, 0, 0], "radius": 1}])";
const std::string kCamera = R"("camera": {"eye": [0, 0, 5], "target": [0, 0, 0]})";

CommandResult render_json(const std::string& text) {
  auto dir = temp_dir();
  write_bytes(dir / "bad.json", text);
  return render_keeping_previous(dir / "bad.json", dir);
}

void expect_json_error(const std::string& text, std::initializer_list<std::string> fragments) {
  CommandResult r = render_json(text);
  expect_bad_input(r, fragments);
  EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
}

TEST(BadJson, SyntaxErrorGivesLineAndColumn) {
  expect_json_error("{\n  \"camera\": {\"eye\": [0,0,5] \"target\": [0,0,0]}\n}\n",
                    {"bad.json: line 2, column 36: JSON syntax error", "expected '}'"});
}

TEST(BadJson, TrailingComma) {
  expect_json_error("{" + kSphere + ",\n}", {"bad.json: line 2, column 1: JSON syntax error"});
}

TEST(BadJson, WrongType) {
  expect_json_error("{" + kSphere + R"(, "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "fovy": "wide"}})",
                    {"bad.json: camera.fovy: expected a number, got a string"});
  expect_json_error(R"({"spheres": {"center": [0, 0, 0]}})", {"bad.json: spheres: expected an array, got an object"});
  expect_json_error(R"({"spheres": [{"center": [0, 0], "radius": 1}]})",
                    {"bad.json: spheres[0].center: expected an array of 3 numbers, got [0,0]"});
}

TEST(BadJson, MissingRequiredField) {
  expect_json_error("{" + kSphere + R"(, "camera": {"target": [0, 0, 0]}})",
                    {"bad.json: camera.eye: expected an array of 3 numbers, got nothing"});
  expect_json_error(R"({"spheres": [{"center": [0, 0, 0]}]})",
                    {"bad.json: spheres[0].radius: expected a number, got nothing"});
}

TEST(BadJson, UnknownFieldIsOneWarningNamingIt) {
  CommandResult r = render_json("{" + kSphere + ", " + kCamera + R"(, "lihgts": []})");
  expect_one_warning(r, {"bad.json: lihgts: unknown field, ignored"});
}

TEST(BadJson, AnalyticShapes) {
  expect_json_error(R"({"tori": [{"center": [0, 0, 0], "major_radius": 1, "minor_radius": -0.1}]})",
                    {"bad.json: tori[0].minor_radius: expected a number > 0"});
  expect_json_error(R"({"tori": [{"center": [0, 0, 0], "axis": [0, 0, 0], "major_radius": 1, "minor_radius": 0.1}]})",
                    {"bad.json: tori[0].axis: expected a non-zero direction"});
  expect_json_error(R"({"tori": [{"center": [0, 0], "major_radius": 1, "minor_radius": 0.1}]})",
                    {"bad.json: tori[0].center: expected an array of 3 numbers"});
  expect_json_error(R"({"cylinders": [{"a": [0, 1, 0], "b": [0, 1, 0], "radius": 0.5}]})",
                    {"bad.json: cylinders[0].b: expected a point more than 1e-150 from a"});
  expect_json_error(R"({"cylinders": [{"a": [0, 0, 0], "b": [0, 1, 0], "radius": 0.5, "caps": "yes"}]})",
                    {"bad.json: cylinders[0].caps: expected"});
  expect_json_error(R"({"capsules": [{"a": [0, 0, 0], "b": [0, 1, 0]}]})",
                    {"bad.json: capsules[0].radius: expected a number, got nothing"});
  expect_json_error(R"({"capsules": [{"a": [0, 0, 1e300], "b": [0, 1, 0], "radius": 1}]})",
                    {"bad.json: capsules[0].a: expected an array of 3 finite numbers"});
  expect_json_error(R"({"capsules": {"a": [0, 0, 0]}})", {"bad.json: capsules: expected an array, got an object"});
}

TEST(BadJson, NothingToDraw) {
  expect_json_error("{" + kCamera + "}", {"bad.json: the scene has no triangles, spheres, tori, cylinders or capsules"});
}

TEST(BadJson, CameraEyeEqualsTarget) {
  expect_json_error("{" + kSphere + R"(, "camera": {"eye": [1, 2, 3], "target": [1, 2, 3]}})",
                    {"bad.json: camera.target: expected a point different from eye, got [1,2,3]"});
}

TEST(BadJson, CameraUpParallelToTheView) {
  expect_json_error("{" + kSphere + R"(, "camera": {"eye": [0, 5, 0], "target": [0, 0, 0]}})",
                    {"bad.json: camera.up: expected a direction not parallel to the view (target - eye = "
                     "[0.0,-5.0,0.0]), got [0.0,1.0,0.0] (the default)"});
  expect_json_error("{" + kSphere + R"(, "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 0, 0]}})",
                    {"bad.json: camera.up: expected a non-zero direction"});
}

TEST(BadJson, CameraTooLargeToRender) {
  expect_json_error(
      "{" + kSphere + R"(, "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "width": 16384, "height": 16384}})",
      {"bad.json: camera.width: 16384x16384: would need about 26.8 GB"});
}

TEST(BadJson, InfinityAndNaN) {
  // JSON has no NaN or Infinity literals; a number too large for a double overflows.
  expect_json_error(R"({"spheres": [{"center": [0, 0, 0], "radius": 1e999}]})",
                    {"bad.json: line 1, column 46: the number 1e999 is out of range, expected a finite number"});
  expect_json_error(R"({"spheres": [{"center": [0, NaN, 0], "radius": 1}]})",
                    {"bad.json: line 1, column 29: JSON syntax error"});
  expect_json_error(R"({"spheres": [{"center": [0, 0, 0], "radius": 1e300}]})",
                    {"bad.json: spheres[0].radius: expected a finite number (within +-3.4e38), got 1e+300"});
  expect_json_error(R"({"meshes": [{"positions": [[0,0,0],[1,0,0],[0,1e200,0]], "triangles": [[0,1,2]]}]})",
                    {"bad.json: meshes[0].positions[2]: expected finite numbers"});
}

TEST(BadJson, TransformThatOverflows) {
  expect_json_error(
      R"({"meshes": [{"positions": [[0,0,0],[1,0,0],[0,1e17,0]], "triangles": [[0,1,2]],
                        "transform": {"scale": 100}}]})",
      {"bad.json: meshes[0].transform: expected a shape and transform that keep every vertex within +-1e18"});
}

TEST(BadJson, Utf16) {
  std::string text = "{" + kSphere + "}", utf16 = "\xFE\xFF";
  for (char c : text) utf16 += std::string{'\0', c};
  expect_json_error(utf16, {"bad.json: UTF-16 text, expected JSON"});
}

TEST(BadJson, EmptyFile) { expect_json_error("", {"bad.json: empty file, expected JSON text"}); }

TEST(BadJson, MissingSceneFile) {
  auto dir = temp_dir();
  expect_bad_input(render_keeping_previous(dir / "nowhere.json", dir), {"nowhere.json: no such file"});
}

TEST(BadJson, MissingObjItRefersTo) {
  expect_json_error(R"({"meshes": [{"obj": "nowhere.obj"}]})",
                    {"bad.json: meshes[0].obj: ", "nowhere.obj: no such file"});
}

TEST(BadJson, FileNameWithNul) {
  expect_json_error(R"({"meshes": [{"obj": "a\u0000b.obj"}]})", {"bad.json: meshes[0].obj: expected a file name"});
}

// Regressions: each of these crashed or ended with exit status 1 before it was checked.
TEST(BadJson, UvGridWithMoreCellsThanTexelsWasADivisionByZero) {
  expect_json_error(
      "{" + kSphere + R"(, "materials": {"m": {"texture": {"procedural": "uv_grid", "size": 4, "cells": 8}}}})",
      {"bad.json: materials.m.texture.cells: expected an integer from 1 to 4, got 8"});
}

TEST(BadJson, ProceduralTextureSizeIsCheckedBeforeAllocating) {
  expect_json_error(
      "{" + kSphere + R"(, "materials": {"m": {"texture": {"procedural": "checker", "size": 1000000000}}}})",
      {"bad.json: materials.m.texture.size: expected an integer from 1 to 4096"});
}

TEST(BadJson, RotateThatIsNotAnArrayWasAnUncaughtTypeError) {
  expect_json_error(R"({"meshes": [{"shape": "box", "transform": {"rotate": 5}}]})",
                    {"bad.json: meshes[0].transform.rotate: expected [x, y, z, degrees] or a list of them, got 5"});
}

TEST(BadJson, ShapeTooFineIsRefusedBeforeMakingIt) {
  expect_json_error(R"({"meshes": [{"shape": "torus", "major_segments": 4096, "minor_segments": 4096}]})",
                    {"bad.json: meshes[0].major_segments: this would make 33554432 triangles, more than the limit of "
                     "4194304 for one shape"});
  expect_json_error(R"({"meshes": [{"shape": "grid", "cells": 0}]})",
                    {"bad.json: meshes[0].cells: expected an integer from 1 to 4096, got 0"});
}

}  // namespace
}  // namespace rastray::test
