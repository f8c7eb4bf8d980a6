// Case parsing: expressions, overrides, and messages that name the file, line and key.
#include <gtest/gtest.h>

#include <fstream>

#include "case/case.hpp"
#include "case/expression.hpp"
#include "support/case_error.hpp"
#include "util/error.hpp"

namespace geosph {
namespace {

const std::string dam_break = std::string(GEOSPH_SOURCE_DIR) + "/cases/dam_break_2d.toml";

TEST(Case, ExpressionsEvaluate) {
  const std::map<std::string, double> v{{"a", 2.0}, {"dp", 0.1}};
  EXPECT_DOUBLE_EQ(evaluate_expression("2 * a + dp / 2", v), 4.05);
  EXPECT_DOUBLE_EQ(evaluate_expression("-(a - 0.5)^2", v), -2.25);
  EXPECT_DOUBLE_EQ(evaluate_expression("sqrt(a * 8)", v), 4.0);
  EXPECT_THROW(evaluate_expression("2 * b", v), InputError);
  EXPECT_THROW(evaluate_expression("2 *", v), InputError);
  EXPECT_THROW(evaluate_expression("1 / (a - 2)", v), InputError);
}

TEST(Case, OverridesApplyAndRescaleGeometry) {
  const Case c = load_case(dam_break, {"geometry.a=0.1", "dp=0.005", "time.end=0.2", "sph.kernel=cubic_spline"});
  EXPECT_DOUBLE_EQ(c.dp, 0.005);
  EXPECT_DOUBLE_EQ(c.t_end, 0.2);
  EXPECT_EQ(c.kernel, KernelChoice::CubicSpline);
  bool found = false;
  for (const auto& r : c.regions)
    if (r.name == "column") {
      EXPECT_DOUBLE_EQ(r.max[0], 0.1);
      EXPECT_DOUBLE_EQ(r.max[1], 0.2);
      found = true;
    }
  EXPECT_TRUE(found);
}

std::string error_of(const std::vector<std::string>& sets) { return case_error(dam_break, sets); }

TEST(Case, UnknownKeysAreNamedWithTheValidOnes) {
  const std::string e = error_of({"sph.alfa=0.1"});
  EXPECT_NE(e.find("sph.alfa"), std::string::npos) << e;
  EXPECT_NE(e.find("alpha"), std::string::npos) << e;  // the valid keys are listed
}

TEST(Case, BadValuesAreNamed) {
  EXPECT_NE(error_of({"dp=-0.01"}).find("'dp'"), std::string::npos);
  EXPECT_NE(error_of({"sph.kernel=gauss"}).find("sph.kernel"), std::string::npos);
  EXPECT_NE(error_of({"geometry.column.min=[0.0]"}).find("geometry.column.min"), std::string::npos);
  EXPECT_NE(error_of({"materials.water.model=\"oil\""}).find("materials.water.model"), std::string::npos);
}

TEST(Case, LineNumbersPointIntoTheFile) {
  const std::string path = std::string(GEOSPH_TEST_OUTPUT) + "_unit_case.toml";
  {
    std::ifstream in(dam_break);
    std::ofstream out(path);
    out << in.rdbuf() << "\n[sph_extra]\nx = 1\n";
  }
  std::string e;
  try {
    load_case(path, {});
  } catch (const InputError& ex) {
    e = ex.what();
  }
  EXPECT_NE(e.find(path + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("sph_extra"), std::string::npos) << e;
}

}  // namespace
}  // namespace geosph
