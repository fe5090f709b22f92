// The "did you mean" hints: nearest words by edit distance, within a third of the word.
#include "vbi/core/text.hpp"

#include <catch2/catch.hpp>

using namespace vbi;

TEST_CASE("nearest_words finds the key a typing slip meant", "[core][text]") {
  const std::vector<std::string> keys{"bridge.spans", "bridge.damage", "bridge.damping_ratio",
                                      "vehicle.speed", "road.class"};
  // A letter dropped, one swapped with its neighbour, one wrong, one added, the case.
  CHECK(nearest_words("bridge.span", keys) == std::vector<std::string>{"bridge.spans"});
  CHECK(nearest_words("bridge.spnas", keys) == std::vector<std::string>{"bridge.spans"});
  CHECK(nearest_words("vehicle.spead", keys) == std::vector<std::string>{"vehicle.speed"});
  CHECK(nearest_words("road.classs", keys) == std::vector<std::string>{"road.class"});
  CHECK(nearest_words("Vehicle.Speed", keys) == std::vector<std::string>{"vehicle.speed"});
  // Nearest first.
  CHECK(nearest_words("bridge.damag", keys).front() == "bridge.damage");
  // Nothing near: no hint rather than a wrong one.
  CHECK(nearest_words("solver.dt", keys).empty());
  CHECK(nearest_words("x", {"y", "z"}).size() == 2);  // one edit of a one-letter word
  CHECK(nearest_words("ab", {"xy"}).empty());
  // The word itself is no suggestion.
  CHECK(nearest_words("road.class", keys).empty());
}

TEST_CASE("did_you_mean writes one hint or none", "[core][text]") {
  CHECK(did_you_mean("[bridg]", {"[bridge]", "[vehicle]"}) == "; did you mean [bridge]?");
  CHECK(did_you_mean("rms", {"rms2", "rmsx", "band_power"}) == "; did you mean rms2 or rmsx?");
  CHECK(did_you_mean("abc", {"abd", "abe", "abf", "abg"}) ==
        "; did you mean abd, abe or abf?");  // at most three
  CHECK(did_you_mean("zzzzzz", {"bridge.spans"}).empty());
}
