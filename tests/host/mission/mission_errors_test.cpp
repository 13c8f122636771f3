// Every way a mission file can be wrong (docs/mission-format.md), one TEST_CASE each: the error is an
// InputError whose what() starts with exactly FILE:LINE:COL: error: KEY: , the position found in the text
// independently of the parser.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "srpctl/mission/input_error.hpp"
#include "srpctl/mission/mission.hpp"
#include "test_support.hpp"

namespace srpctl::mission::test {
namespace {

const std::string& M = kMinimalMission;

// An explicit-plant mission, for the matrix-shape cases.
const std::string kExplicit = R"([mission]
name = "explicit"

[plant]
model = "explicit"
A = [[0.0, 1.0], [0.0, 0.0]]
B = [[0.0], [1.0]]
C = [[1.0, 0.0]]

[controller]
sample_time = 0.1

[observer]
poles = [-1.0, -2.0, -3.0]

[scenario]
horizon = 10.0
)";

std::string expect_file_error(const std::filesystem::path& file) {
  try {
    load_mission(file);
  } catch (const InputError& error) {
    INFO("what(): " << error.what());
    CHECK(std::string(error.what()).rfind(file.string() + ":0:0: error: <file>: ", 0) == 0);
    CHECK(error.position().line == 0);
    CHECK(error.position().column == 0);
    return error.reason();
  }
  FAIL("the mission loaded; expected InputError at 0:0");
  return {};
}

TEST_CASE("the minimal mission of these tests is valid", "[mission]") {
  const Mission m = load_text(M);
  CHECK(m.mission.name == "minimal");
  CHECK(m.dimensions.states == 4);
  const Mission e = load_text(kExplicit);
  CHECK(e.dimensions.states == 2);
}

// ---- the file as a whole ----

TEST_CASE("a missing file is rejected at 0:0", "[mission]") {
  ScratchDirectory scratch;
  const std::string reason = expect_file_error(scratch.path() / "absent.toml");
  CHECK(reason.find("cannot open") != std::string::npos);
}

TEST_CASE("a directory instead of a file is rejected at 0:0", "[mission]") {
  ScratchDirectory scratch;
  const std::string reason = expect_file_error(scratch.path());
  CHECK(reason.find("not a regular file") != std::string::npos);
}

TEST_CASE("a 100 MB file is rejected at 0:0 without being read", "[mission]") {
  ScratchDirectory scratch;
  const std::filesystem::path file = scratch.path() / "huge.toml";
  { std::ofstream create(file); }
  std::filesystem::resize_file(file, 100u * 1000u * 1000u);  // sparse: no 100 MB on disk, and none read
  const auto start = std::chrono::steady_clock::now();
  const std::string reason = expect_file_error(file);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(reason.find("100000000 bytes") != std::string::npos);
  CHECK(seconds < 0.05);  // reading 100 MB would take far longer
}

TEST_CASE("a file of exactly the size limit is read, one byte more is not", "[mission]") {
  ScratchDirectory scratch;
  const std::filesystem::path file = scratch.path() / "limit.toml";
  std::string text = M + "#";
  text.resize(static_cast<std::size_t>(kMaxMissionFileBytes), '#');  // a comment up to the limit
  write_text(file, text);
  CHECK(load_mission(file).mission.name == "minimal");
  write_text(file, text + "#");
  expect_file_error(file);
}

TEST_CASE("a file that is not TOML is rejected at the parser's line and column", "[mission]") {
  const std::string text = "[mission]\nname = \"x\"\nthis is not toml\n";
  // toml++ reads the bare key `this`, expects '=' and points at the `i` of `is` that it saw instead.
  const std::string reason = expect_error(text, at(text, "is not"), "<toml>");
  CHECK(reason.find("expected valid TOML") != std::string::npos);
}

TEST_CASE("a duplicate key is a TOML error at the second definition", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 0.1\nsample_time = 0.2");
  expect_error(text, after(text, "sample_time = 0.1\nsample_time = "), "<toml>");  // at the value
}

TEST_CASE("a file that is not UTF-8 is a TOML error", "[mission]") {
  const std::string text = replace(M, "name = \"minimal\"", "name = \"min\xff\"");
  // toml++ points at the last valid character before the invalid byte.
  expect_error(text, at(text, "n\xff"), "<toml>");
}

// ---- unknown keys and sections ----

TEST_CASE("an unknown section is rejected at its header", "[mission]") {
  const std::string text = M + "\n[plnat]\nmodel = \"paper\"\n";
  expect_error(text, at(text, "plnat"), "plnat");
}

TEST_CASE("an unknown top-level key is rejected", "[mission]") {
  const std::string text = "horizon = 5.0\n" + M;
  expect_error(text, "1:1", "horizon");
}

TEST_CASE("a misspelt key is reported as unknown, not as the key it was meant to be", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sampletime = 0.1");
  const std::string reason = expect_error(text, at(text, "sampletime"), "controller.sampletime");
  CHECK(reason.find("sample_time") != std::string::npos);  // the valid keys are listed
}

TEST_CASE("a sub-table inside a section is an unknown key", "[mission]") {
  const std::string text = M + "\n[controller.extra]\nx = 1\n";
  expect_error(text, at(text, "extra"), "controller.extra");
}

// ---- missing keys and tables ----

TEST_CASE("a missing required key is reported at its table header", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1\n", "");
  expect_error(text, at(text, "[controller]"), "controller.sample_time");
}

TEST_CASE("a missing required table is reported at 1:1", "[mission]") {
  const std::string text = replace(replace(M, "[controller]\n", ""), "sample_time = 0.1\n", "");
  const std::string reason = expect_error(text, "1:1", "controller");
  CHECK(reason.find("missing table [controller]") != std::string::npos);
}

TEST_CASE("a missing mission name is reported at the [mission] header", "[mission]") {
  const std::string text = replace(M, "name = \"minimal\"\n", "");
  expect_error(text, at(text, "[mission]"), "mission.name");
}

TEST_CASE("a section that is not a table is rejected", "[mission]") {
  const std::string text = "controller = 5\n" + replace(replace(M, "[controller]\n", ""), "sample_time = 0.1\n", "");
  const std::string reason = expect_error(text, at(text, "5"), "controller");
  CHECK(reason.find("expected a table") != std::string::npos);
}

// ---- types ----

TEST_CASE("a string where a number is expected is rejected at the value", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = \"0.1\"");
  const std::string reason = expect_error(text, at(text, "\"0.1\""), "controller.sample_time");
  CHECK(reason.find("is a string; expected a number") != std::string::npos);
}

TEST_CASE("a float where an integer is expected is rejected", "[mission]") {
  const std::string text = M + "[plant]\ndimension = 2.0\n";
  expect_error(text, after(text, "dimension = "), "plant.dimension");
}

TEST_CASE("a number where a boolean is expected is rejected", "[mission]") {
  const std::string text = replace(M, "[observer]\n", "[observer]\ndisturbance = 1\n");
  expect_error(text, after(text, "disturbance = "), "observer.disturbance");
}

TEST_CASE("an unknown keyword is rejected with the valid choices", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 0.1\ndesign = \"lq\"");
  const std::string reason = expect_error(text, at(text, "\"lq\""), "controller.design");
  CHECK(reason.find("\"lqr\", \"place\", \"hinf\"") != std::string::npos);
}

TEST_CASE("a date where a number is expected is rejected", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 2026-12-13");
  expect_error(text, after(text, "sample_time = "), "controller.sample_time");
}

// ---- ranges ----

TEST_CASE("a zero sample time is rejected", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 0.0");
  expect_error(text, after(text, "sample_time = "), "controller.sample_time");
}

TEST_CASE("a negative sample time is rejected", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = -0.1");
  const std::string reason = expect_error(text, after(text, "sample_time = "), "controller.sample_time");
  CHECK(reason.find("> 0") != std::string::npos);
}

TEST_CASE("a negative gravitational parameter is rejected", "[mission]") {
  const std::string text = replace(M, "name = \"minimal\"", "name = \"minimal\"\nmu = -3.986e14");
  expect_error(text, at(text, "-3.986e14"), "mission.mu");
}

const std::string kCannonball = "\n[srp]\nmodel = \"cannonball\"\narea = 0.09\nmass = 4.0\ncr = 1.3\n";

TEST_CASE("a zero spacecraft mass is rejected", "[mission]") {
  const std::string text = M + replace(kCannonball, "mass = 4.0", "mass = 0");
  expect_error(text, after(text, "mass = "), "srp.mass");
}

TEST_CASE("a negative area is rejected", "[mission]") {
  const std::string text = M + replace(kCannonball, "area = 0.09", "area = -0.09");
  expect_error(text, at(text, "-0.09"), "srp.area");
}

TEST_CASE("a radiation-pressure coefficient outside 1 to 2 is rejected", "[mission]") {
  const std::string text = M + replace(kCannonball, "cr = 1.3", "cr = 2.5");
  expect_error(text, at(text, "2.5"), "srp.cr");
}

TEST_CASE("a gamma backoff of 1 is rejected", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 0.1\ngamma_backoff = 1.0");
  expect_error(text, after(text, "gamma_backoff = "), "controller.gamma_backoff");
}

TEST_CASE("a horizon shorter than one sample is rejected", "[mission]") {
  const std::string text = replace(M, "meco_position", "horizon = 0.05\nmeco_position");
  expect_error(text, at(text, "0.05"), "scenario.horizon");
}

// ---- NaN and infinity (TOML has nan and inf literals) ----

TEST_CASE("nan is rejected", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = nan");
  const std::string reason = expect_error(text, at(text, "nan"), "controller.sample_time");
  CHECK(reason.find("expected a finite number") != std::string::npos);
}

TEST_CASE("inf inside a matrix is rejected at the entry", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 0.1\nQ = [1.0, +inf, 1.0, 1.0]");
  const std::string reason = expect_error(text, at(text, "+inf"), "controller.Q");
  CHECK(reason.find("diagonal entry 2") != std::string::npos);
}

TEST_CASE("minus infinity inside a vector is rejected at the entry", "[mission]") {
  const std::string text = replace(M, "meco_position = [7.0e6, 0.0]", "meco_position = [7.0e6, -inf]");
  expect_error(text, at(text, "-inf"), "scenario.meco_position");
}

TEST_CASE("nan as the imaginary part of a pole is rejected", "[mission]") {
  const std::string text = replace(M, "poles = [-1.0, -1.1,", "poles = [[-1.0, nan], -1.1,");
  expect_error(text, at(text, "nan"), "observer.poles");
}

// ---- matrices ----

TEST_CASE("a non-square A is rejected", "[mission]") {
  const std::string text = replace(kExplicit, "A = [[0.0, 1.0], [0.0, 0.0]]", "A = [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]");
  const std::string reason = expect_error(text, at(text, "[[0.0, 1.0, 0.0]"), "plant.A");
  CHECK(reason.find("2x3; expected a square matrix") != std::string::npos);
}

TEST_CASE("a B with the wrong number of rows is rejected", "[mission]") {
  const std::string text = replace(kExplicit, "B = [[0.0], [1.0]]", "B = [[0.0], [1.0], [2.0]]");
  expect_error(text, at(text, "[[0.0], [1.0], [2.0]]"), "plant.B");
}

TEST_CASE("a C with the wrong number of columns is rejected", "[mission]") {
  const std::string text = replace(kExplicit, "C = [[1.0, 0.0]]", "C = [[1.0, 0.0, 0.0]]");
  expect_error(text, at(text, "[[1.0, 0.0, 0.0]]"), "plant.C");
}

TEST_CASE("a G with the wrong number of rows is rejected", "[mission]") {
  const std::string text = replace(kExplicit, "C = [[1.0, 0.0]]", "C = [[1.0, 0.0]]\nG = [[1.0]]");
  expect_error(text, at(text, "[[1.0]]"), "plant.G");
}

TEST_CASE("a Q of the wrong size is rejected", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 0.1\nQ = [1.0, 1.0, 1.0]");
  const std::string reason = expect_error(text, at(text, "[1.0, 1.0, 1.0]"), "controller.Q");
  CHECK(reason.find("3x3; expected 4x4") != std::string::npos);
}

TEST_CASE("an R of the wrong size is rejected", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 0.1\nR = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]");
  expect_error(text, at(text, "[[1.0, 0.0, 0.0]"), "controller.R");
}

TEST_CASE("a matrix mixing numbers and rows is neither a diagonal nor a list of rows", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 0.1\nQ = [1.0, [1.0, 0.0], 1.0, 1.0]");
  const std::string reason = expect_error(text, at(text, "[1.0, 0.0]"), "controller.Q");
  CHECK(reason.find("a diagonal") != std::string::npos);
}

TEST_CASE("a matrix with rows of unequal length is rejected at the short row", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 0.1\nR = [[1.0, 0.0], [0.0]]");
  expect_error(text, at(text, "[0.0]]"), "controller.R");
}

TEST_CASE("a matrix that is a number is rejected", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 0.1\nR = 1.0");
  expect_error(text, after(text, "R = "), "controller.R");
}

TEST_CASE("an empty matrix is rejected", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 0.1\nR = []");
  expect_error(text, at(text, "[]"), "controller.R");
}

TEST_CASE("a string inside a matrix is rejected at the entry", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 0.1\nR = [[1.0, 0.0], [0.0, \"1\"]]");
  const std::string reason = expect_error(text, at(text, "\"1\""), "controller.R");
  CHECK(reason.find("entry (2, 2)") != std::string::npos);
}

TEST_CASE("a Q that is not symmetric is rejected", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1",
                                   "sample_time = 0.1\nQ = [[1.0, 0.5, 0.0, 0.0], [0.4, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]");
  const std::string reason = expect_error(text, at(text, "[[1.0, 0.5"), "controller.Q");
  CHECK(reason.find("not symmetric: entry (1, 2)") != std::string::npos);
}

TEST_CASE("a Q that is not positive semidefinite is rejected", "[mission]") {
  // Eigenvalues of [[1, 2], [2, 1]] are 3 and -1.
  const std::string text = replace(M, "sample_time = 0.1",
                                   "sample_time = 0.1\nQ = [[1.0, 2.0, 0.0, 0.0], [2.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]");
  const std::string reason = expect_error(text, at(text, "[[1.0, 2.0"), "controller.Q");
  CHECK(reason.find("smallest eigenvalue -1") != std::string::npos);
  CHECK(reason.find("semidefinite") != std::string::npos);
}

TEST_CASE("a Q with a negative diagonal entry is rejected", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 0.1\nQ = [1.0, 1.0, -1.0, 1.0]");
  expect_error(text, at(text, "[1.0, 1.0, -1.0"), "controller.Q");
}

TEST_CASE("a singular positive semidefinite Q is accepted", "[mission]") {
  // [[1, 1], [1, 1]] has eigenvalues 0 and 2: semidefinite, and its computed 0 may be slightly negative.
  const Mission m = load_text(replace(M, "sample_time = 0.1",
                                      "sample_time = 0.1\nQ = [[1.0, 1.0, 0.0, 0.0], [1.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1e-9]]"));
  CHECK(m.controller.Q(0, 1) == 1.0);
}

TEST_CASE("an R that is not symmetric is rejected", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 0.1\nR = [[1.0, 0.1], [0.0, 1.0]]");
  expect_error(text, at(text, "[[1.0, 0.1]"), "controller.R");
}

TEST_CASE("a singular R is not positive definite", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 0.1\nR = [1.0, 0.0]");
  const std::string reason = expect_error(text, at(text, "[1.0, 0.0]"), "controller.R");
  CHECK(reason.find("positive definite") != std::string::npos);
}

TEST_CASE("an R whose zero eigenvalue is lost in rounding is not positive definite", "[mission]") {
  // [[1, 1], [1, 1 + 1e-17]]: 1 + 1e-17 rounds to 1, so R is exactly singular.
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 0.1\nR = [[1.0, 1.0], [1.0, 1.00000000000000001]]");
  expect_error(text, at(text, "[[1.0, 1.0]"), "controller.R");
}

// ---- poles ----

TEST_CASE("a pole on the imaginary axis is rejected", "[mission]") {
  const std::string text = replace(M, "poles = [-1.0, -1.1,", "poles = [[0.0, 1.0], [0.0, -1.0],");
  const std::string reason = expect_error(text, at(text, "[0.0, 1.0]"), "observer.poles");  // at the pole
  CHECK(reason.find("open left half plane") != std::string::npos);
}

TEST_CASE("a pole in the right half plane is rejected", "[mission]") {
  const std::string text = replace(M, "poles = [-1.0, -1.1,", "poles = [1.0, -1.1,");
  expect_error(text, after(text, "poles = ["), "observer.poles");
}

TEST_CASE("a complex pole without its conjugate is rejected", "[mission]") {
  const std::string text = replace(M, "poles = [-1.0, -1.1,", "poles = [[-1.0, 0.5], [-1.0, 0.5],");
  const std::string reason = expect_error(text, at(text, "[-1.0, 0.5]"), "observer.poles");
  CHECK(reason.find("conjugate") != std::string::npos);
}

TEST_CASE("a pole that is neither a number nor a pair re im is rejected", "[mission]") {
  const std::string text = replace(M, "poles = [-1.0, -1.1,", "poles = [[-1.0, 0.5, 0.0], -1.1,");
  expect_error(text, at(text, "[-1.0, 0.5, 0.0]"), "observer.poles");
}

TEST_CASE("too few observer poles for the disturbance-augmented observer are rejected", "[mission]") {
  const std::string text = replace(M, "poles = [-1.0, -1.1, -1.2, -1.3, -1.4, -1.5]", "poles = [-1.0, -1.1, -1.2, -1.3, -1.4]");
  const std::string reason = expect_error(text, at(text, "[-1.0, -1.1, -1.2, -1.3, -1.4]"), "observer.poles");
  CHECK(reason.find("expected 6 (4 plant states + 2 disturbance states") != std::string::npos);
  CHECK(reason.find("(or 4, the plant states' alone)") != std::string::npos);
}

TEST_CASE("the plant states' poles alone derive the disturbance poles (design.md 2.2 example)", "[mission]") {
  const std::string text = replace(M, "poles = [-1.0, -1.1, -1.2, -1.3, -1.4, -1.5]", "poles = [-1.0, -1.1, -1.2, -1.3]");
  const Mission m = load_text(text);
  REQUIRE(m.observer.poles.size() == 6);
  CHECK(m.observer.disturbance_poles_derived);
  CHECK(m.observer.poles[3] == std::complex<double>(-1.3, 0.0));
  CHECK(m.observer.poles[4] == std::complex<double>(0.8 * -1.0, 0.0));
  CHECK(m.observer.poles[5] == std::complex<double>(0.8 * -1.0 * 1.05, 0.0));
}

TEST_CASE("controller poles of the wrong count are rejected", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 0.1\ndesign = \"place\"\npoles = [-1.0, -2.0]");
  expect_error(text, at(text, "[-1.0, -2.0]"), "controller.poles");
}

TEST_CASE("design = place without controller poles is rejected at the header", "[mission]") {
  const std::string text = replace(M, "sample_time = 0.1", "sample_time = 0.1\ndesign = \"place\"");
  expect_error(text, at(text, "[controller]"), "controller.poles");
}

// ---- vectors and cross-section consistency ----

TEST_CASE("a target position with the wrong number of axes is rejected", "[mission]") {
  const std::string text = replace(M, "target_position = [-7.0e6, 1.0e6]", "target_position = [-7.0e6, 1.0e6, 0.0]");
  expect_error(text, at(text, "[-7.0e6, 1.0e6, 0.0]"), "guidance.target_position");
}

TEST_CASE("a MECO position at the origin is rejected", "[mission]") {
  const std::string text = replace(M, "meco_position = [7.0e6, 0.0]", "meco_position = [0.0, 0.0]");
  expect_error(text, at(text, "[0.0, 0.0]"), "scenario.meco_position");
}

TEST_CASE("the paper model in 3D is rejected", "[mission]") {
  const std::string text = M + "\n[plant]\nmodel = \"paper\"\ndimension = 3\n";
  expect_error(text, after(text, "dimension = "), "plant.dimension");
}

TEST_CASE("a dimension other than 2 or 3 is rejected", "[mission]") {
  const std::string text = M + "\n[plant]\ndimension = 4\n";
  expect_error(text, after(text, "dimension = "), "plant.dimension");
}

TEST_CASE("matrices with a physical model are rejected", "[mission]") {
  const std::string text = M + "\n[plant]\nmodel = \"gravity-gradient\"\nA = [1.0, 1.0, 1.0, 1.0]\n";
  expect_error(text, at(text, "[1.0, 1.0, 1.0, 1.0]"), "plant.A");
}

TEST_CASE("a dimension with the explicit model is rejected", "[mission]") {
  const std::string text = replace(kExplicit, "model = \"explicit\"", "model = \"explicit\"\ndimension = 2");
  expect_error(text, after(text, "dimension = "), "plant.dimension");
}

TEST_CASE("an explicit plant without A is rejected at the [plant] header", "[mission]") {
  const std::string text = replace(kExplicit, "A = [[0.0, 1.0], [0.0, 0.0]]\n", "");
  expect_error(text, at(text, "[plant]"), "plant.A");
}

TEST_CASE("a physical plant without [guidance] is rejected", "[mission]") {
  const std::string text = replace(replace(replace(M, "[guidance]\n", ""), "target_position = [-7.0e6, 1.0e6]\n", ""),
                                   "time_of_flight = 3000.0\n", "");
  expect_error(text, "1:1", "guidance");
}

TEST_CASE("[guidance] with an explicit plant is rejected", "[mission]") {
  const std::string text = kExplicit + "\n[guidance]\ntime_of_flight = 10.0\n";
  expect_error(text, at(text, "[guidance]"), "guidance");
}

TEST_CASE("a zero time of flight is rejected", "[mission]") {
  const std::string text = replace(M, "time_of_flight = 3000.0", "time_of_flight = 0");
  expect_error(text, after(text, "time_of_flight = "), "guidance.time_of_flight");
}

TEST_CASE("a Lambert branch for a zero-revolution arc is rejected", "[mission]") {
  const std::string text = replace(M, "time_of_flight = 3000.0", "time_of_flight = 3000.0\nbranch = \"high\"");
  expect_error(text, at(text, "\"high\""), "guidance.branch");
}

TEST_CASE("a negative revolution count is rejected", "[mission]") {
  const std::string text = replace(M, "time_of_flight = 3000.0", "time_of_flight = 3000.0\nrevolutions = -1");
  expect_error(text, after(text, "revolutions = "), "guidance.revolutions");
}

}  // namespace
}  // namespace srpctl::mission::test
