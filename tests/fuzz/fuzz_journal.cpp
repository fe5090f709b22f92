// libFuzzer target: the study journal reader (io/journal), as --resume meets a damaged
// journal.jsonl. Any input must end in a list of valid records (or an InputError: a journal
// whose records carry no checksum is refused). The seeds: checked records, and unchecked ones.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "vbi/core/error.hpp"
#include "vbi/io/journal.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path dir = "/tmp/vbi_fuzz_journal_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string plan = "{\"ensemble.profiles\": \"4\"}\n";
  std::ofstream(dir / "plan.json") << plan;
  std::ofstream(dir / "journal.jsonl", std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const vbi::JournalShape shape{8, 2, 2, 1, 5};
    for (const vbi::SampleResult& r : vbi::read_journal(dir.string(), plan, shape)) {
      if (r.index >= shape.n_samples || r.psd.size() != shape.n_signals ||
          r.indicators.size() != shape.n_signals * shape.n_indicators)
        __builtin_trap();
      if (r.draws.size() != shape.n_draws &&
          !(r.status == vbi::SampleStatus::failed && r.draws.empty()))
        __builtin_trap();
      for (const auto& psd : r.psd)
        if (!psd.empty() && psd.size() != shape.n_bins) __builtin_trap();
    }
  } catch (const vbi::InputError&) {
  }
  return 0;
}
