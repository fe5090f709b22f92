#include "vbi/analysis/study_answer.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "vbi/core/error.hpp"

namespace vbi {
namespace {


// What answer.md shows in a cell: short; the sentence above the table says what they mean.
std::string cell_text(const PowerAnalysis& a, const PowerSettings& settings) {
  switch (a.verdict) {
    case PowerVerdict::detected:
      return std::to_string(*a.crossings_needed);
    case PowerVerdict::no_change:
      return "no change";
    case PowerVerdict::not_supported:
      return "unresolved: ~" + rounded_up_count(a.crossings_estimate) +
             (a.replicates_needed ? ", ~" + std::to_string(*a.replicates_needed) + " replicates"
                                  : std::string());
    case PowerVerdict::beyond_plan: {
      const std::size_t largest =
          *std::max_element(settings.crossings.begin(), settings.crossings.end());
      return "> " + std::to_string(largest) + " (~" + rounded_up_count(a.crossings_required) + ")";
    }
    case PowerVerdict::no_spread:
      return "no spread";
    case PowerVerdict::too_few:
      return "too few";
  }
  return "";
}

std::string markdown_field(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// The columns' headings for answer.md: the group's `key=value` pairs that not every group shares
// (none without axes), then the level: its label, or `key=value` where the labels are the values.
std::vector<std::string> short_headings(const StudyPlan& plan, const StudyAnswer& answer) {
  const auto tokens = [](const std::string& label) {
    std::vector<std::string> out;
    std::istringstream in(label);
    for (std::string t; in >> t;) out.push_back(t);
    return out;
  };
  std::vector<std::vector<std::string>> groups;
  for (const StudyAnswer::Column& c : answer.columns) groups.push_back(tokens(c.group_label));
  const auto shared = [&](const std::string& token) {
    return std::all_of(groups.begin(), groups.end(), [&](const std::vector<std::string>& g) {
      return std::find(g.begin(), g.end(), token) != g.end();
    });
  };
  const bool labelled = plan.condition.labels != plan.condition.values;
  std::vector<std::string> headings;
  for (std::size_t i = 0; i < answer.columns.size(); ++i) {
    std::string heading;
    for (const std::string& t : groups[i])
      if (!shared(t)) heading += (heading.empty() ? "" : " ") + t;
    const std::string& level = answer.columns[i].level_label;
    heading +=
        (heading.empty() ? "" : ", ") + (labelled ? level : plan.condition.key + "=" + level);
    headings.push_back(heading);
  }
  return headings;
}

}  // namespace

StudyAnswer study_answer(const StudyPlan& plan, const StudySummary& summary) {
  StudyAnswer answer;
  for (const std::string& signal : plan.signals)
    for (Indicator indicator : plan.indicators)
      answer.rows.push_back(signal + "_" + to_string(indicator));
  std::map<std::string, std::size_t> row_of;
  for (std::size_t r = 0; r < answer.rows.size(); ++r) row_of[answer.rows[r]] = r;
  // One column per group and changed level, the groups in plan order.
  std::vector<std::vector<std::size_t>> column_of(summary.groups.size(),
                                                  std::vector<std::size_t>(plan.n_levels(), 0));
  for (std::size_t g = 0; g < summary.groups.size(); ++g)
    for (std::size_t l = 1; l < plan.n_levels(); ++l) {
      column_of[g][l] = answer.columns.size();
      answer.columns.push_back(
          {summary.groups[g].group, summary.groups[g].label, plan.condition.labels[l]});
    }
  answer.cells.assign(answer.rows.size(), std::vector<AnswerCell>(answer.columns.size()));
  for (std::size_t g = 0; g < summary.groups.size(); ++g)
    for (const IndicatorSummary& ind : summary.groups[g].indicators)
      for (const LevelSummary& level : ind.levels) {
        if (level.is_reference) continue;
        AnswerCell& cell = answer.cells[row_of.at(ind.name)][column_of[g][level.level]];
        cell.present = true;
        cell.verdict = level.power.verdict;
        cell.crossings_needed = level.power.crossings_needed.value_or(0);
        cell.text = cell_text(level.power, plan.power);
      }
  return answer;
}

std::string answer_markdown(const StudyPlan& plan, const StudyAnswer& answer) {
  std::ostringstream out;
  const PowerSettings& s = plan.power;
  out << "Crossings needed so that the mean indicator over that many crossings tells the level "
         "from the reference with AUC >= "
      << format_number(s.target_auc) << ", stated from the lower bound of its "
      << format_number(100 * (1 - s.false_detection))
      << " % interval (a stated number is too small with probability <= "
      << format_number(s.false_detection) << "), " << plan.replicates
      << " replicates a level. \"no change\": the data do not establish a change; "
         "\"unresolved: ~n, ~N replicates\": a change, but its size is not resolved well enough "
         "to state a number (about n crossings if it is as estimated; about N replicates would "
         "resolve it); \"> n_max (~n)\": resolved, but more than the plan's largest n.\n\n";
  out << "| indicator |";
  for (const std::string& heading : short_headings(plan, answer))
    out << " " << markdown_field(heading) << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < answer.columns.size(); ++i) out << "---|";
  out << "\n";
  for (std::size_t r = 0; r < answer.rows.size(); ++r) {
    out << "| " << answer.rows[r] << " |";
    for (const AnswerCell& cell : answer.cells[r])
      out << " " << (cell.present ? markdown_field(cell.text) : std::string()) << " |";
    out << "\n";
  }
  return out.str();
}

}  // namespace vbi
