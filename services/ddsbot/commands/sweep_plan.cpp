#include "commands/sweep_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <set>

#include "ddsbot_config/closest_key.hpp"

namespace ddsbot::launcher {

namespace {

// The whole text as a finite number, else nullopt.
std::optional<double> number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t from = 0;
  for (;;) {
    const std::size_t at = text.find(separator, from);
    parts.push_back(text.substr(from, at == std::string::npos ? std::string::npos : at - from));
    if (at == std::string::npos) return parts;
    from = at + 1;
  }
}

bool is_number_type(const config::ParamDoc& doc) {
  return doc.type == "number" || doc.type == "integer";
}

// A:STEP:B, both ends included: the values A + i*STEP up to B, with B itself
// when the steps land on it within rounding (0:0.1:0.3 has 0.3).
std::vector<double> range_values(const std::string& key, const std::string& text) {
  const std::vector<std::string> parts = split(text, ':');
  std::optional<double> low = number(parts[0]);
  std::optional<double> step = number(parts[1]);
  std::optional<double> high = number(parts[2]);
  for (const auto& [part, value] :
       {std::pair{parts[0], low}, std::pair{parts[1], step}, std::pair{parts[2], high}}) {
    if (!value) throw SweepError(key + ": '" + part + "' is not a number (in " + text + ")");
  }
  if (*step <= 0.0) {
    throw SweepError(key + ": the step of " + text + " must be more than 0");
  }
  if (*high < *low) {
    throw SweepError(key + ": " + text + " has no values (its end is below its start)");
  }
  const double spans = (*high - *low) / *step;
  if (spans > static_cast<double>(kMaxSweepRuns) * 100.0) {
    throw SweepError(key + ": " + text + " has more values than any sweep can run");
  }
  const auto count = static_cast<std::size_t>(std::floor(spans + 1e-9)) + 1;
  std::vector<double> values;
  for (std::size_t i = 0; i < count; ++i) {
    double value = *low + static_cast<double>(i) * *step;
    // 0.1 * 3 is 0.30000000000000004: print and set what the user wrote.
    value = std::stod(value_text(value, false));
    values.push_back(value);
  }
  return values;
}

}  // namespace

std::string declared_path(const std::string& key) {
  std::string path;
  for (std::size_t i = 0; i < key.size(); ++i) {
    if (key[i] == '[') {
      const std::size_t close = key.find(']', i);
      if (close == std::string::npos) return key;
      path += "[]";
      i = close;
    } else {
      path += key[i];
    }
  }
  for (const char* wheels : {"motors.", "true_motors."}) {
    for (const char* side : {"left.", "right."}) {
      const std::string from = std::string(wheels) + side;
      const std::size_t at = path.find(from);
      if (at != std::string::npos && (at == 0 || path[at - 1] == '.')) {
        path.replace(at, from.size(), std::string(wheels) + "<wheel>.");
      }
    }
  }
  return path;
}

SweepAxis parse_axis(const std::string& text, const std::vector<config::ParamDoc>& docs) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw SweepError("--set " + text + ": give KEY=A:STEP:B or KEY=V1,V2,...");
  }
  SweepAxis axis;
  axis.key = text.substr(0, equals);
  const std::string values = text.substr(equals + 1);
  const std::string path = declared_path(axis.key);
  const config::ParamDoc* doc = nullptr;
  std::vector<std::string> numeric;
  for (const config::ParamDoc& d : docs) {
    if (d.path == path) doc = &d;
    if (!is_number_type(d)) continue;
    // Suggestions are spelled as the user writes keys: a wheel by name.
    const std::size_t wheel = d.path.find("<wheel>");
    if (wheel == std::string::npos) {
      numeric.push_back(d.path);
    } else {
      for (const char* side : {"left", "right"}) {
        numeric.push_back(std::string(d.path).replace(wheel, 7, side));
      }
    }
  }
  if (doc == nullptr) {
    std::string message = axis.key + ": no such key";
    if (auto close = config::closest_key(axis.key, numeric)) message += " (did you mean " + *close + "?)";
    throw SweepError(message + "; `ddsbot params` lists every key");
  }
  if (!is_number_type(*doc)) {
    throw SweepError(axis.key + ": not a number (it is " + doc->type +
                     "): only numeric keys can be swept");
  }
  axis.integral = doc->integral;
  if (values.empty()) throw SweepError(axis.key + ": no values");
  const std::size_t colons = static_cast<std::size_t>(std::count(values.begin(), values.end(), ':'));
  if (colons == 2) {
    axis.values = range_values(axis.key, values);
  } else if (colons == 0) {
    for (const std::string& part : split(values, ',')) {
      const std::optional<double> value = number(part);
      if (!value) throw SweepError(axis.key + ": '" + part + "' is not a number");
      axis.values.push_back(*value);
    }
  } else {
    throw SweepError(axis.key + ": " + values + " is neither A:STEP:B nor V1,V2,...");
  }
  if (doc->bounds) {
    for (double value : axis.values) {
      if (!doc->bounds->contains(value)) {
        throw SweepError(axis.key + ": " + value_text(value, axis.integral) + " is out of its range (" +
                         doc->range + ")");
      }
    }
  }
  if (axis.integral) {
    for (double value : axis.values) {
      if (value != std::floor(value)) {
        throw SweepError(axis.key + ": an integer, not " + value_text(value, false));
      }
    }
  }
  return axis;
}

std::size_t run_count(const SweepPlan& plan) {
  std::size_t count = plan.seeds > 0 ? static_cast<std::size_t>(plan.seeds) : 0;
  for (const SweepAxis& axis : plan.axes) {
    if (!axis.values.empty() && count > std::numeric_limits<std::size_t>::max() / axis.values.size()) {
      return std::numeric_limits<std::size_t>::max();
    }
    count *= axis.values.size();
  }
  return count;
}

void check_plan(const SweepPlan& plan, bool force) {
  if (plan.axes.empty()) throw SweepError("nothing to sweep: give --set KEY=A:STEP:B at least once");
  std::set<std::string> keys;
  for (const SweepAxis& axis : plan.axes) {
    if (!keys.insert(axis.key).second) throw SweepError(axis.key + ": swept twice");
    if (plan.seeds > 1 && (axis.key == kSeedKey || axis.key == kNoiseKey)) {
      throw SweepError(axis.key + ": --seeds sets it; give one or the other");
    }
  }
  const std::size_t runs = run_count(plan);
  if (runs > kMaxSweepRuns && !force) {
    throw SweepError("the sweep makes " + std::to_string(runs) + " runs, more than " +
                     std::to_string(kMaxSweepRuns) + ": check the steps, or pass --force");
  }
}

std::vector<SweepPoint> expand(const SweepPlan& plan) {
  std::vector<SweepPoint> points;
  const std::size_t combinations = run_count(plan) / static_cast<std::size_t>(plan.seeds);
  for (std::size_t c = 0; c < combinations; ++c) {
    std::vector<double> values(plan.axes.size());
    std::size_t rest = c;
    for (std::size_t a = plan.axes.size(); a-- > 0;) {
      const std::vector<double>& axis = plan.axes[a].values;
      values[a] = axis[rest % axis.size()];
      rest /= axis.size();
    }
    for (int s = 1; s <= plan.seeds; ++s) {
      points.push_back({points.size(), values, plan.seeds > 1 ? s : 0});
    }
  }
  return points;
}

std::string value_text(double value, bool integral) {
  char text[40];
  if (integral) {
    std::snprintf(text, sizeof text, "%lld", static_cast<long long>(std::llround(value)));
  } else {
    std::snprintf(text, sizeof text, "%.10g", value);
  }
  return text;
}

}  // namespace ddsbot::launcher
