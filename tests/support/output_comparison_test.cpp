// The golden comparison's rule (support/output_comparison.hpp) against hand-made outputs: a real
// number passes within the stated fraction of its column's scale and fails beyond it, near a zero
// crossing too; integers, text, headers, rows and JSON members are compared exactly.
#include "output_comparison.hpp"

#include <catch2/catch.hpp>

using vbi::test::compare_csv;
using vbi::test::compare_json;

TEST_CASE("output comparison: a CSV real within the column's scale passes, beyond it fails",
          "[golden]") {
  const std::string reference = "t,disp,label\n0,0.5,ok\n0.001,-2,ok\n0.002,1e-12,ok\n";
  CHECK(compare_csv(reference, reference, 0.0).same());
  // Column disp: scale 2, tolerance 1e-9 * 2 = 2e-9.
  const auto near =
      compare_csv(reference, "t,disp,label\n0,0.500000001,ok\n0.001,-2,ok\n0.002,1e-12,ok\n", 1e-9);
  CHECK(near.same());
  CHECK(near.largest_relative == Approx(5e-10).epsilon(1e-6));
  CHECK(near.largest_where == "column disp, row 1");
  CHECK_FALSE(
      compare_csv(reference, "t,disp,label\n0,0.500000005,ok\n0.001,-2,ok\n0.002,1e-12,ok\n", 1e-9)
          .same());
  // The value near zero may move by the column's tolerance, far beyond its own 1e-9.
  CHECK(
      compare_csv(reference, "t,disp,label\n0,0.5,ok\n0.001,-2,ok\n0.002,1e-9,ok\n", 1e-9).same());
  CHECK_FALSE(
      compare_csv(reference, "t,disp,label\n0,0.5,ok\n0.001,-2,ok\n0.002,3e-9,ok\n", 1e-9).same());
  // The time column has its own scale (0.002): 1e-9 of it is 2e-12.
  CHECK_FALSE(
      compare_csv(reference, "t,disp,label\n0,0.5,ok\n0.00100001,-2,ok\n0.002,1e-12,ok\n", 1e-9)
          .same());
}

TEST_CASE("output comparison: integers, text, rows and headers exactly", "[golden]") {
  const std::string reference = "index,seed,value,status\n0,11,1.5,ok\n1,12,2.5,\n";
  CHECK_FALSE(
      compare_csv(reference, "index,seed,value,status\n0,11,1.5,ok\n1,13,2.5,\n", 0.1).same());
  CHECK_FALSE(
      compare_csv(reference, "index,seed,value,status\n0,11,1.5,ok\n1,12,2.5,nan\n", 0.1).same());
  CHECK_FALSE(compare_csv(reference, "index,seed,value,status\n0,11,1.5,ok\n", 0.1).same());
  CHECK_FALSE(
      compare_csv(reference, "index,seed,value,status\n0,11,1.5,ok\n1,12,x,\n", 0.1).same());
  CHECK_FALSE(
      compare_csv(reference, "index,seed,status,value\n0,11,ok,1.5\n1,12,,2.5\n", 0.1).same());
  // A column added to the output: allowed only when asked; a missing one never.
  const std::string wider = "index,seed,value,status,extra\n0,11,1.5,ok,9\n1,12,2.5,,9\n";
  CHECK_FALSE(compare_csv(reference, wider, 0.1).same());
  CHECK(compare_csv(reference, wider, 0.1, true).same());
  CHECK_FALSE(compare_csv(wider, reference, 0.1, true).same());
  // 2.5 -> 2.6 is within 0.1 of the value column's scale 2.5.
  CHECK(compare_csv(reference, "index,seed,value,status\n0,11,1.5,ok\n1,12,2.6,\n", 0.1).same());
}

TEST_CASE("output comparison: JSON members, strings and integers exactly, reals per path",
          "[golden]") {
  const std::string reference = R"({"n": 3, "label": "speed=15", "groups": [
    {"median": 0.5, "band_hz": [4.5, 6.5]}, {"median": 1e-6, "band_hz": [1.0, 2.0]}]})";
  CHECK(compare_json(reference, reference, 0.0).same());
  // groups[].median has the scale 0.5: the second group's 1e-6 may move by 1e-9 * 0.5 = 5e-10
  // (4e-4 of itself), not by 6e-10.
  CHECK(compare_json(reference, R"({"n": 3, "label": "speed=15", "groups": [
    {"median": 0.5, "band_hz": [4.5, 6.5]}, {"median": 1.0004e-6, "band_hz": [1.0, 2.0]}]})",
                     1e-9)
            .same());
  CHECK_FALSE(compare_json(reference, R"({"n": 3, "label": "speed=15", "groups": [
    {"median": 0.5, "band_hz": [4.5, 6.5]}, {"median": 1.0006e-6, "band_hz": [1.0, 2.0]}]})",
                           1e-9)
                  .same());
  CHECK_FALSE(compare_json(reference, R"({"n": 4, "label": "speed=15", "groups": [
    {"median": 0.5, "band_hz": [4.5, 6.5]}, {"median": 1e-6, "band_hz": [1.0, 2.0]}]})",
                           1e-9)
                  .same());
  CHECK_FALSE(compare_json(reference, R"({"n": 3, "label": "speed=16", "groups": [
    {"median": 0.5, "band_hz": [4.5, 6.5]}, {"median": 1e-6, "band_hz": [1.0, 2.0]}]})",
                           1e-9)
                  .same());
  CHECK_FALSE(compare_json(reference, R"({"label": "speed=15", "n": 3, "groups": [
    {"median": 0.5, "band_hz": [4.5, 6.5]}, {"median": 1e-6, "band_hz": [1.0, 2.0]}]})",
                           1e-9)
                  .same());
  CHECK_FALSE(compare_json(reference, R"({"n": 3, "label": "speed=15", "groups": [
    {"median": 0.5, "band_hz": [4.5, 6.5]}]})",
                           1e-9)
                  .same());
  CHECK_FALSE(compare_json(reference, "{\"n\": 3,", 1e-9).same());
}

TEST_CASE("output comparison: tolerances by column pattern, the first match", "[golden]") {
  using vbi::test::ColumnTolerances;
  const auto tolerances = ColumnTolerances::parse("*_acc 2e-2, t 0, * 1e-6");
  CHECK(tolerances.of("axle1_acc") == 2e-2);
  CHECK(tolerances.of("axle1_disp") == 1e-6);
  CHECK(tolerances.of("t") == 0.0);
  CHECK(tolerances.of("_acc") == 2e-2);
  CHECK(tolerances.largest() == 2e-2);
  CHECK(ColumnTolerances::parse("body_* 1e-3").of("body_acc") == 1e-3);
  CHECK_THROWS_AS(ColumnTolerances::parse("body_* 1e-3").of("axle1_acc"), std::invalid_argument);
  for (const char* bad : {"", "* ", "* x", "* -1e-9", "* 1e-9 extra", "*a* 1e-9", "* 1e-9,"})
    CHECK_THROWS_AS(ColumnTolerances::parse(bad), std::invalid_argument);
  // A CSV column with no stated tolerance is an error, not a pass.
  CHECK_THROWS_AS(
      vbi::test::compare_csv("a,b\n1.5,2.5\n", "a,b\n1.5,2.5\n", ColumnTolerances::parse("a 1e-9")),
      std::invalid_argument);
}
