#pragma once
/// \file
/// The answer a study exists to give, as one table: a row per indicator, a column per group and
/// changed condition level, in each cell the crossings needed (power_analysis.hpp) or why no
/// number is stated. `vbi study` prints it and writes it as answer.md and answer.csv.

#include <string>
#include <vector>

#include "vbi/analysis/power_analysis.hpp"
#include "vbi/analysis/study_summary.hpp"

namespace vbi {

/// One cell of the answer.
struct AnswerCell {
  bool present = false;  ///< the indicator applies to the group (else the cell is empty)
  PowerVerdict verdict = PowerVerdict::too_few;
  std::size_t crossings_needed = 0;  ///< verdict detected
  std::string text;                  ///< what answer.md shows: the number, or why not
};

struct StudyAnswer {
  std::vector<std::string> rows;  ///< indicator names `<signal>_<indicator>`, plan order
  struct Column {
    std::size_t group = 0;
    std::string group_label;  ///< "all" without axes
    std::string level_label;
  };
  std::vector<Column> columns;                 ///< groups in plan order, each its changed levels
  std::vector<std::vector<AnswerCell>> cells;  ///< [row][column]
};

/// The answer of `summary`.
StudyAnswer study_answer(const StudyPlan& plan, const StudySummary& summary);

/// answer.md: a sentence on what the numbers mean (target, error rate, replicates), then the
/// table in Markdown.
std::string answer_markdown(const StudyPlan& plan, const StudyAnswer& answer);


}  // namespace vbi
