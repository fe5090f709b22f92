// libFuzzer target: the INI reader and the parameter declarations (Config, read_parameters,
// to_scenario, read_study with its open sections). Any input must end in typed values or an
// InputError.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "vbi/core/error.hpp"
#include "vbi/io/config.hpp"
#include "vbi/io/parameters.hpp"
#include "vbi/io/study_parameters.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = "/tmp/vbi_fuzz_config_" + std::to_string(::getpid()) + ".ini";
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const vbi::Config config = vbi::Config::from_sources(path, {});
    vbi::read_study(config);
  } catch (const vbi::InputError&) {
  }
  ::unlink(path.c_str());
  return 0;
}
