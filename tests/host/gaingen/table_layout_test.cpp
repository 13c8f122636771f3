// The parts of Phi - I, Gamma and C that the firmware tables store (table_layout.hpp), and the emitter's
// refusal of a design whose dropped parts are not zero: one test per matrix and source (the double
// design, the quantized raws). gaingen::design builds the structure, so these designs are the paper's
// with one entry changed, as a bug in the design would change it.
#include "srpctl/gaingen/table_layout.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <optional>
#include <string>

#include "srpctl/gaingen/design.hpp"
#include "srpctl/gaingen/emit.hpp"
#include "srpctl/gaingen/quantize.hpp"
#include "srpctl/mission/mission.hpp"

namespace {

namespace gg = srpctl::gaingen;
namespace ms = srpctl::mission;
using Catch::Matchers::Contains;

struct PaperTables {
  ms::Mission mission = ms::load_mission(std::string(SRPCTL_MISSIONS_DIR) + "/paper.toml");
  gg::Design design = gg::design(mission);
  std::optional<gg::QuantizedDesign> quantized = gg::quantize(design, mission);
  Eigen::Index n = design.plant.A.rows();
};

const PaperTables& paper_tables() {
  static const PaperTables p;
  return p;
}

std::string emit(const PaperTables& p) {
  return gg::emit_header(gg::EmitInput{p.mission, p.design, p.quantized, "paper.toml", "0"});
}

}  // namespace

TEST_CASE("the stored parts are the plant rows of Phi - I and Gamma and the plant columns of C", "[gaingen][layout]") {
  const PaperTables& p = paper_tables();
  const Eigen::Index n = p.n, nz = p.design.observer.A.rows(), nu = p.design.Bd.cols();
  REQUIRE(nz == n + 2);
  const Eigen::MatrixXd phi_minus_i = p.design.observer.A - Eigen::MatrixXd::Identity(nz, nz);
  CHECK(gg::phi_minus_i_plant_rows(phi_minus_i, n, "x") == phi_minus_i.topRows(n));
  CHECK(gg::phi_minus_i_plant_rows(phi_minus_i, n, "x").rightCols(nz - n) == p.design.Gd);
  Eigen::MatrixXd gamma = Eigen::MatrixXd::Zero(nz, nu);
  gamma.topRows(n) = p.design.Bd;
  gamma(n, 0) = -0.0;  // either sign of zero is the structure
  CHECK(gg::gamma_plant_rows(gamma, n, "x") == p.design.Bd);
  CHECK(gg::c_plant_columns(p.design.observer.C, n, "x") == p.design.plant.C);
  CHECK(gg::c_plant_columns(p.quantized->c.raw, n, "x") == p.quantized->c.raw.leftCols(n));
  CHECK_THROWS_WITH(gg::c_plant_columns(p.design.plant.C, n + 1, "C"),
                    Contains("C: is 2x4, smaller than the stored 2x5"));
}

TEST_CASE("emit_header refuses a design whose Phi - I has a nonzero disturbance row", "[gaingen][layout]") {
  PaperTables p = paper_tables();
  p.design.observer.A(p.n + 1, 0) = 0.25;  // a disturbance state driven by a plant state
  CHECK_THROWS_AS(emit(p), std::invalid_argument);
  CHECK_THROWS_WITH(emit(p), Contains("gains.hpp: observer.A - I: entry (5, 0) is 0.25;") &&
                                 Contains("expected Phi - I with zero disturbance rows"));
}

TEST_CASE("emit_header refuses a design whose C has a nonzero disturbance column", "[gaingen][layout]") {
  PaperTables p = paper_tables();
  p.design.observer.C(1, p.n) = 0.5;  // a sensor that sees a disturbance state
  CHECK_THROWS_WITH(emit(p), Contains("gains.hpp: observer.C: entry (1, 4) is 0.5") &&
                                 Contains("expected C with zero disturbance columns"));
}

TEST_CASE("emit_header refuses quantized Phi - I with a nonzero disturbance row", "[gaingen][layout]") {
  PaperTables p = paper_tables();
  p.quantized->phi_minus_i.raw(p.n, p.n) = 1.0;
  CHECK_THROWS_WITH(emit(p), Contains("gains.hpp: quantized phi_minus_i: entry (4, 4) is 1;"));
}

TEST_CASE("emit_header refuses quantized Gamma with a nonzero disturbance row", "[gaingen][layout]") {
  PaperTables p = paper_tables();
  p.quantized->gamma.raw(p.n + 1, 1) = -3.0;  // a command that moves a disturbance state
  CHECK_THROWS_WITH(emit(p), Contains("gains.hpp: quantized gamma: entry (5, 1) is -3;") &&
                                 Contains("expected Gamma with zero disturbance rows"));
}

TEST_CASE("emit_header refuses quantized C with a nonzero disturbance column", "[gaingen][layout]") {
  PaperTables p = paper_tables();
  p.quantized->c.raw(0, p.n + 1) = 7.0;
  CHECK_THROWS_WITH(emit(p), Contains("gains.hpp: quantized c: entry (0, 5) is 7;"));
}

TEST_CASE("emit_all renders what the four emitters render one by one, the tables SHA-256 in each", "[gaingen][emit]") {
  const PaperTables& p = paper_tables();
  gg::EmitInput in{p.mission, p.design, p.quantized, "paper.toml", "0"};
  in.identifier = "other_name";
  in.stem = "flight_gains";
  const gg::GeneratedFiles all = gg::emit_all(in);
  CHECK(all.header == gg::emit_header(in));
  CHECK(all.c_header == gg::emit_c_header(in));
  CHECK(all.c_source == gg::emit_c_source(in));
  std::string json;
  all.json([&json](std::string_view chunk) { json += chunk; });
  CHECK(json == gg::emit_json(in));
  const std::string sha = gg::tables_sha256(in);
  REQUIRE(sha.size() == 64);
  for (const std::string* text :
       std::initializer_list<const std::string*>{&all.header, &all.c_header, &all.c_source, &json})
    CHECK_THAT(*text, Contains(sha));
}
