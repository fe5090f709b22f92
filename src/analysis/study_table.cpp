#include "vbi/analysis/study_table.hpp"

#include <limits>

namespace vbi {
namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

StudyTable::StudyTable(const StudyPlan& plan)
    : n_columns_(plan.signals.size() * plan.indicators.size()),
      n_draws_(plan.draws.size()),
      replicates_(plan.replicates),
      status_(plan.n_samples(), 0),
      driven_speed_(plan.n_samples(), nan),
      draws_(plan.n_samples() * plan.draws.size(), nan),
      values_(plan.n_cells()) {}

SampleStatus StudyTable::status(std::size_t index) const {
  return status_[index] == 1   ? SampleStatus::ok
         : status_[index] == 2 ? SampleStatus::failed
                               : SampleStatus::pending;
}

bool StudyTable::add(const SampleResult& r) {
  if (r.status == SampleStatus::pending || r.index >= status_.size()) return false;
  const std::uint8_t s = r.status == SampleStatus::ok ? 1 : 2;
  if (status_[r.index] == 1 || (status_[r.index] == 2 && s == 2)) return false;
  if (status_[r.index] == 0) ++n_done_;
  status_[r.index] = s;
  driven_speed_[r.index] = r.driven_speed;
  for (std::size_t d = 0; d < n_draws_; ++d)
    draws_[r.index * n_draws_ + d] = d < r.draws.size() ? r.draws[d] : nan;
  const std::size_t cell = r.index / replicates_, replicate = r.index % replicates_;
  auto& cell_values = values_[cell];
  if (cell_values.empty()) cell_values.assign(n_columns_, std::vector<double>(replicates_, nan));
  if (s == 1) {
    failures_.erase(r.index);
    for (std::size_t q = 0; q < n_columns_; ++q) cell_values[q][replicate] = r.indicators[q];
  } else {
    failures_[r.index] = Failure{r.message, r.indicators};
  }
  return true;
}

SampleResult StudyTable::result(std::size_t index) const {
  SampleResult r;
  r.index = index;
  r.status = status(index);
  r.driven_speed = driven_speed_[index];
  r.draws.assign(draws_.begin() + static_cast<long>(index * n_draws_),
                 draws_.begin() + static_cast<long>((index + 1) * n_draws_));
  if (r.status == SampleStatus::failed) {
    const Failure& f = failures_.at(index);
    r.message = f.message;
    r.indicators = f.indicators;
  } else if (r.status == SampleStatus::ok) {
    const auto& cell_values = values_[index / replicates_];
    for (std::size_t q = 0; q < n_columns_; ++q)
      r.indicators.push_back(cell_values[q][index % replicates_]);
  }
  return r;
}

}  // namespace vbi
