// libFuzzer target: the road CSV reader (road/road_file) and the resampling of what it accepts.
// Any input must end in a result or a XyFileError/SpecError; anything else is a crash.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "vbi/core/error.hpp"
#include "vbi/road/road_file.hpp"
#include "vbi/road/measured_profile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = "/tmp/vbi_fuzz_road_" + std::to_string(::getpid()) + ".csv";
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const vbi::MeasuredProfile p = vbi::read_road_file(path);
    if (p.x.size() >= 2)
      vbi::resample(p, p.x.front(), p.x.back(), 0.5 * (p.x.back() - p.x.front()) + 1e-3);
  } catch (const vbi::XyFileError&) {
  } catch (const vbi::SpecError&) {
  } catch (const vbi::PreconditionError&) {  // a span the resampling refuses (e.g. infinite)
  }
  ::unlink(path.c_str());
  return 0;
}
