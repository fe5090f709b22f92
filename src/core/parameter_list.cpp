#include "vbi/core/parameter_list.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "vbi/core/error.hpp"

namespace vbi {

bool Range::contains(double x) const {
  if (min_open ? !(x > min) : !(x >= min)) return false;
  if (max_open ? !(x < max) : !(x <= max)) return false;
  return true;
}

std::string Range::describe() const {
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  if (has_min && has_max) {
    if (!min_open && !max_open) return format_number(min) + " .. " + format_number(max);
    return std::string(min_open ? "(" : "[") + format_number(min) + ", " + format_number(max) +
           (max_open ? ")" : "]");
  }
  if (has_min) return (min_open ? "> " : ">= ") + format_number(min);
  if (has_max) return (max_open ? "< " : "<= ") + format_number(max);
  return "";
}

double parse_number(const std::string& key, const std::string& text) {
  const std::optional<double> value = as_finite_number(text);
  if (!value) {
    // "10,15" or "10 | 15" where one number is read: a list written to a one-value key.
    const bool looks_like_list =
        trim(text).find_first_of(",|;") != std::string::npos && !is_hexadecimal(text);
    throw InputError(key, text,
                     is_hexadecimal(text) ? "must be a finite decimal number (hexadecimal is not read)"
                     : looks_like_list    ? "must be a finite number (one value, not a list)"
                                          : "must be a finite number");
  }
  return *value;
}

long parse_integer(const std::string& key, const std::string& text) {
  const std::string t = trim(text);
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(t.c_str(), &end, 10);
  if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE)
    throw InputError(key, text, "must be an integer");
  return value;
}

std::vector<std::string> split_list(const std::string& key, const std::string& text) {
  std::vector<std::string> items;
  const std::string t = trim(text);
  if (t.empty()) return items;
  // getline drops a last empty item: "15," must be refused as "15,,15" is.
  if (t.back() == ',') throw InputError(key, text, "empty item in the comma list");
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    item = trim(item);
    if (item.empty()) throw InputError(key, text, "empty item in the comma list");
    items.push_back(item);
  }
  return items;
}

namespace {

void check_range(const std::string& key, const std::string& text, double value, const Range& r,
                 const std::string& unit) {
  if (!r.contains(value))
    throw InputError(key, text,
                     "must be " + r.describe() + (unit.empty() ? "" : " [" + unit + "]"));
}

/// The check of a value for the integer field `Int` in `range`, from the text `text`.
template <class Int>
Int checked_integer(const std::string& key, const std::string& text, double value, Range range) {
  if (value != std::floor(value)) throw InputError(key, text, "must be an integer");
  if (!range.contains(value))
    throw InputError(key, text, "must be an integer " + range.describe());
  if (value < static_cast<double>(std::numeric_limits<Int>::min()) ||
      value > static_cast<double>(std::numeric_limits<Int>::max()))
    throw InputError(key, text,
                     "must be at most " + std::to_string(std::numeric_limits<Int>::max()));
  return static_cast<Int>(value);
}

template <class Int>
void add_integer(ParameterList& list, const std::string& key, Int& field, const std::string& unit,
                 const std::string& help, Range range) {
  list.declare(
      {key, unit, "", range.describe().empty() ? "integer" : "integer " + range.describe(), help},
      [&field, key, range](const std::string& text) {
        const long value = parse_integer(key, text);
        if (!range.contains(static_cast<double>(value)))
          throw InputError(key, text, "must be an integer " + range.describe());
        // The field's own type bounds it too: 4294967316 must not wrap to 20 in an int.
        const bool too_small =
            value < 0 ? value < static_cast<long>(std::numeric_limits<Int>::min()) : false;
        const bool too_large =
            value > 0 && static_cast<unsigned long>(value) >
                             static_cast<unsigned long>(std::numeric_limits<Int>::max());
        if (too_small || too_large)
          throw InputError(key, text,
                           "must be at most " + std::to_string(std::numeric_limits<Int>::max()));
        field = static_cast<Int>(value);
      },
      [&field] { return std::to_string(field); },
      {[&field, key, range](double value) {
         field = checked_integer<Int>(key, format_number(value), value, range);
       },
       [&field]() -> std::optional<double> { return static_cast<double>(field); }});
}

}  // namespace

void ParameterList::declare(ParameterInfo info, Parser parse, const Printer& print) {
  declare(std::move(info), std::move(parse), print, NumberAccess{});
}

void ParameterList::declare(ParameterInfo info, Parser parse, const Printer& print,
                            NumberAccess number) {
  if (is_declared(info.key))
    throw std::logic_error("ParameterList: key " + info.key + " declared twice");
  info.default_text = print();
  infos_.push_back(std::move(info));
  parsers_.push_back(std::move(parse));
  printers_.push_back(print);
  numbers_.push_back(std::move(number));
}

void ParameterList::add(const std::string& key, double& field, const std::string& unit,
                        const std::string& help, Range range) {
  declare(
      {key, unit, "", range.describe(), help},
      [&field, key, range, unit](const std::string& text) {
        const double value = parse_number(key, text);
        check_range(key, text, value, range, unit);
        field = value;
      },
      [&field] { return format_number(field); },
      {[&field, key, range, unit](double value) {
         check_range(key, format_number(value), value, range, unit);
         field = value;
       },
       [&field]() -> std::optional<double> { return field; }});
}

void ParameterList::add(const std::string& key, int& field, const std::string& unit,
                        const std::string& help, Range range) {
  add_integer(*this, key, field, unit, help, range);
}
void ParameterList::add(const std::string& key, std::size_t& field, const std::string& unit,
                        const std::string& help, Range range) {
  add_integer(*this, key, field, unit, help, range);
}

void ParameterList::add(const std::string& key, bool& field, const std::string& help) {
  declare(
      {key, "", "", "true | false", help},
      [&field, key](const std::string& text) {
        const std::string t = trim(text);
        if (t != "true" && t != "false") throw InputError(key, text, "must be true or false");
        field = t == "true";
      },
      [&field] { return std::string(field ? "true" : "false"); });
}

void ParameterList::add(const std::string& key, std::string& field, const std::string& help) {
  declare(
      {key, "", "", "text", help}, [&field](const std::string& text) { field = trim(text); },
      [&field] { return field; });
}

void ParameterList::add_file(const std::string& key, std::string& field,
                             const std::string& help) {
  ParameterInfo info{key, "", "", "a file name", help};
  info.is_file_path = true;
  declare(
      std::move(info), [&field](const std::string& text) { field = trim(text); },
      [&field] { return field; });
}

void ParameterList::add(const std::string& key, std::optional<double>& field,
                        const std::string& unit, const std::string& help, Range range,
                        const std::string& default_text) {
  declare(
      {key, unit, "", range.describe(), help},
      [&field, key, range, unit](const std::string& text) {
        if (trim(text).empty()) {
          field.reset();
          return;
        }
        const double value = parse_number(key, text);
        check_range(key, text, value, range, unit);
        field = value;
      },
      [&field] { return field ? format_number(*field) : std::string(); },
      {[&field, key, range, unit](double value) {
         check_range(key, format_number(value), value, range, unit);
         field = value;
       },
       [&field] { return field; }});
  infos_.back().default_text = default_text;
}

void ParameterList::add(const std::string& key, std::vector<double>& field, const std::string& unit,
                        const std::string& help, Range each, std::size_t min_count) {
  std::string allowed = "comma list";
  if (!each.describe().empty()) allowed += ", each " + each.describe();
  declare(
      {key, unit, "", allowed, help},
      [&field, key, each, unit, min_count](const std::string& text) {
        std::vector<double> values;
        for (const std::string& item : split_list(key, text)) {
          double v = 0.0;
          try {
            v = parse_number(key, item);
          } catch (const InputError&) {
            throw InputError(key, text,
                             item.find_first_of("|; \t") != std::string::npos
                                 ? "must be a comma list of finite numbers: separate the "
                                   "values with ',' (e.g. 15, 15)"
                                 : "must be a comma list of finite numbers");
          }
          if (!each.contains(v))
            throw InputError(
                key, text,
                "every value must be " + each.describe() + (unit.empty() ? "" : " [" + unit + "]"));
          values.push_back(v);
        }
        if (values.size() < min_count)
          throw InputError(key, text, "give at least " + std::to_string(min_count) + " values");
        field = std::move(values);
      },
      [&field] { return join_numbers(field); },
      {[&field, key, each, unit, min_count](double value) {
         const std::string text = format_number(value);
         if (!each.contains(value))
           throw InputError(
               key, text,
               "every value must be " + each.describe() + (unit.empty() ? "" : " [" + unit + "]"));
         if (min_count > 1)
           throw InputError(key, text, "give at least " + std::to_string(min_count) + " values");
         field = {value};
       },
       [&field]() -> std::optional<double> {
         if (field.size() != 1) return std::nullopt;
         return field.front();
       }});
}

void ParameterList::add(const std::string& key, std::vector<std::string>& field,
                        const std::string& help, const std::vector<std::string>& choices) {
  declare(
      {key, "", "", choices.empty() ? "comma list" : "comma list of " + join(choices, " | "), help},
      [&field, key, choices](const std::string& text) {
        std::vector<std::string> items = split_list(key, text);
        for (const std::string& item : items) {
          bool ok = choices.empty();
          for (const std::string& c : choices) ok = ok || item == c;
          if (!ok) throw InputError(key, item, "each item must be one of " + join(choices, ", "));
        }
        field = std::move(items);
      },
      [&field] { return join(field, ","); });
}

void ParameterList::add_choice(const std::string& key, std::string& field, const std::string& help,
                               const std::vector<std::string>& choices) {
  declare(
      {key, "", "", join(choices, " | "), help},
      [&field, key, choices](const std::string& text) {
        const std::string t = trim(text);
        for (const std::string& c : choices)
          if (t == c) {
            field = t;
            return;
          }
        throw InputError(key, text, "must be one of " + join(choices, ", "));
      },
      [&field] { return field; });
}

std::size_t ParameterList::index_of(const std::string& key) const {
  for (std::size_t i = 0; i < infos_.size(); ++i)
    if (infos_[i].key == key) return i;
  return infos_.size();
}

bool ParameterList::is_declared(const std::string& key) const {
  return index_of(key) < infos_.size();
}

void ParameterList::set(const std::string& key, const std::string& text) {
  const std::size_t i = index_of(key);
  if (i == infos_.size()) throw InputError(key, text, "unknown key (see vbi --help for the keys)");
  parsers_[i](text);
}

void ParameterList::set_number(const std::string& key, double value) {
  const std::size_t i = index_of(key);
  if (i == infos_.size())
    throw InputError(key, format_number(value), "unknown key (see vbi --help for the keys)");
  if (!numbers_[i].set)
    throw InputError(key, format_number(value),
                     "takes no number (it is " + infos_[i].allowed + ")");
  if (!std::isfinite(value)) throw InputError(key, format_number(value), "must be a finite number");
  numbers_[i].set(value);
}

std::optional<double> ParameterList::number(const std::string& key) const {
  const std::size_t i = index_of(key);
  if (i == infos_.size() || !numbers_[i].get) return std::nullopt;
  return numbers_[i].get();
}

bool ParameterList::takes_number(const std::string& key) const {
  const std::size_t i = index_of(key);
  return i < infos_.size() && static_cast<bool>(numbers_[i].set);
}

std::vector<std::pair<std::string, std::string>> ParameterList::values() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t i = 0; i < infos_.size(); ++i) {
    const std::string text = printers_[i]();
    if (!text.empty()) out.emplace_back(infos_[i].key, text);
  }
  return out;
}

}  // namespace vbi
