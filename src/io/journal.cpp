#include "vbi/io/journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "vbi/core/error.hpp"

namespace vbi {
namespace {
using json = nlohmann::ordered_json;
}  // namespace

namespace {

/// JSON has no NaN or infinity: the journal writes them as the strings "nan", "inf", "-inf" so
/// that every value reads back as it was.
json journal_number(double x) {
  if (std::isfinite(x)) return json(x);
  return json(std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf"));
}

bool read_journal_number(const json& j, double& x) {
  if (j.is_number()) {
    x = j.get<double>();
    return true;
  }
  if (!j.is_string()) return false;
  const std::string s = j.get<std::string>();
  if (s == "nan")
    x = std::nan("");
  else if (s == "inf")
    x = std::numeric_limits<double>::infinity();
  else if (s == "-inf")
    x = -std::numeric_limits<double>::infinity();
  else
    return false;
  return true;
}

/// One journal line as a result, or false if the line is not a valid record of this plan.
bool parse_journal_line(const std::string& line, const JournalShape& shape, SampleResult& r) {
  const json j = json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return false;
  const auto field = [&](const char* name) -> const json* {
    const auto it = j.find(name);
    return it == j.end() ? nullptr : &*it;
  };
  const json *index = field("index"), *status = field("status"), *message = field("message"),
             *speed = field("speed"), *indicators = field("indicators"),
             *draws = field("draws"), *psd = field("psd");
  if (!index || !index->is_number_unsigned() || !status || !status->is_string() || !message ||
      !message->is_string() || !speed || !indicators || !indicators->is_array() || !draws ||
      !draws->is_array() || !psd || !psd->is_array())
    return false;
  r.index = index->get<std::size_t>();
  if (r.index >= shape.n_samples) return false;
  const std::string s = status->get<std::string>();
  if (s != "ok" && s != "failed") return false;
  r.status = s == "ok" ? SampleStatus::ok : SampleStatus::failed;
  r.message = message->get<std::string>();
  if (!read_journal_number(*speed, r.driven_speed)) return false;
  const std::size_t n = shape.n_signals;
  if (indicators->size() != n * shape.n_indicators || psd->size() != n) return false;
  // A failed sample may have stopped before its draws were all made.
  if (draws->size() != shape.n_draws && !(r.status == SampleStatus::failed && draws->empty()))
    return false;
  r.indicators.assign(indicators->size(), 0.0);
  for (std::size_t q = 0; q < indicators->size(); ++q)
    if (!read_journal_number((*indicators)[q], r.indicators[q])) return false;
  r.draws.assign(draws->size(), 0.0);
  for (std::size_t q = 0; q < draws->size(); ++q)
    if (!read_journal_number((*draws)[q], r.draws[q])) return false;
  r.psd.assign(n, {});
  for (std::size_t k = 0; k < n; ++k) {
    if (!(*psd)[k].is_array()) return false;
    const json& spectrum = (*psd)[k];
    if (!spectrum.empty() && spectrum.size() != shape.n_bins) return false;
    r.psd[k].resize(spectrum.size());
    for (std::size_t b = 0; b < spectrum.size(); ++b)
      if (!read_journal_number(spectrum[b], r.psd[k][b])) return false;
  }
  return true;
}

}  // namespace

std::vector<SampleResult> read_journal(const std::string& folder, const std::string& plan_json,
                                       const JournalShape& shape) {
  const std::filesystem::path dir(folder);
  std::ifstream plan(dir / "plan.json");
  if (!plan) throw InputError("--resume", folder, "holds no plan.json: nothing to resume");
  std::stringstream text;
  text << plan.rdbuf();
  // Parsed strictly: an empty or garbage plan.json is no plan, not "not unequal" to this one.
  const json found = json::parse(text.str(), nullptr, false);
  if (found.is_discarded() || !found.is_object())
    throw InputError("--resume", folder, "its plan.json is not a valid plan (empty or damaged)");
  if (found != json::parse(plan_json))
    throw InputError("--resume", folder,
                     "holds an ensemble of another plan (plan.json differs from these keys)");

  const std::filesystem::path journal_path = dir / "journal.jsonl";
  std::ifstream journal(journal_path, std::ios::binary);
  std::string content((std::istreambuf_iterator<char>(journal)), std::istreambuf_iterator<char>());
  // A last line cut by a kill is cut back, so that the next append starts a line of its own.
  const std::size_t complete =
      content.rfind('\n') == std::string::npos ? 0 : content.rfind('\n') + 1;
  if (complete < content.size()) {
    std::error_code ec;
    std::filesystem::resize_file(journal_path, complete, ec);
    if (ec) throw InputError("--resume", folder, "cannot repair journal.jsonl: " + ec.message());
    content.resize(complete);
  }
  std::vector<SampleResult> done;
  std::vector<bool> seen(shape.n_samples, false);
  std::istringstream lines(content);
  std::string line;
  while (std::getline(lines, line)) {
    SampleResult r;
    // An invalid line (tampered, another plan's) or a repeated index is skipped: that sample is
    // simply run again, and the rest of the journal still counts.
    if (!parse_journal_line(line, shape, r) || seen[r.index]) continue;
    seen[r.index] = true;
    done.push_back(std::move(r));
  }
  return done;
}

void append_journal(const std::string& folder, const std::vector<SampleResult>& results) {
  std::string text;
  for (const SampleResult& r : results) {
    if (r.status == SampleStatus::pending) continue;
    json j;
    j["index"] = r.index;
    j["status"] = to_string(r.status);
    j["message"] = r.message;
    j["speed"] = journal_number(r.driven_speed);
    json indicators = json::array(), draws = json::array(), psd = json::array();
    for (double v : r.indicators) indicators.push_back(journal_number(v));
    for (double v : r.draws) draws.push_back(journal_number(v));
    for (const auto& spectrum_values : r.psd) {
      json spectrum = json::array();
      for (double d : spectrum_values) spectrum.push_back(journal_number(d));
      psd.push_back(spectrum);
    }
    j["indicators"] = indicators;
    j["draws"] = draws;
    j["psd"] = psd;
    text += j.dump() + "\n";
  }
  const std::string path = (std::filesystem::path(folder) / "journal.jsonl").string();
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(path, "", std::string("cannot append: ") + std::strerror(errno));
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      throw InputError(path, "", std::string("cannot append: ") + std::strerror(error));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  // The journal is what --resume trusts: on disk before the next chunk starts.
  const bool synced = ::fsync(fd) == 0;
  const int error = errno;
  ::close(fd);
  if (!synced)
    throw InputError(path, "", std::string("cannot write to disk: ") + std::strerror(error));
}

}  // namespace vbi
