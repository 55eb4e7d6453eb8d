#include "value_range.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "sas/core/check.h"

namespace sas::cli {

namespace value_range {

double parse_number(const std::string& part, const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(part.c_str(), &end);
  SAS_THROW_UNLESS(!part.empty() && end == part.c_str() + part.size() && std::isfinite(value),
                   option, ": '", text, "' is not START:END:STEP or a number ('", part, "')");
  return value;
}

}  // namespace value_range

std::vector<double> parse_range(const std::string& text, const std::string& option) {
  using namespace value_range;
  // A list: each item a range or a value.
  if (text.find(',') != std::string::npos) {
    std::vector<double> values;
    std::stringstream items(text);
    for (std::string item; std::getline(items, item, ',');) {
      SAS_THROW_UNLESS(!item.empty(), option, ": '", text, "' has an empty item");
      for (double v : parse_range(item, option)) values.push_back(v);
    }
    return values;
  }
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ':');) parts.push_back(part);
  SAS_THROW_UNLESS(parts.size() == 1 || parts.size() == 3, option, ": '", text,
                   "' is not START:END:STEP or a number");
  if (parts.size() == 1) return {parse_number(parts[0], option, text)};
  const double start = parse_number(parts[0], option, text);
  const double end = parse_number(parts[1], option, text);
  const double step = parse_number(parts[2], option, text);
  SAS_THROW_UNLESS(step > 0.0, option, ": the step must be > 0, got ", step);
  const double count = std::floor(std::abs(end - start) / step + 1e-9);
  SAS_THROW_UNLESS(count < 1e6, option, ": '", text, "' has more than a million values");
  const double direction = end >= start ? 1.0 : -1.0;
  std::vector<double> values;
  for (int i = 0; i <= static_cast<int>(count); ++i) values.push_back(start + direction * i * step);
  return values;
}

}  // namespace sas::cli
