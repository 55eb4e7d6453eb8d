#include "sas/io/vessel_damping_writer.h"

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

#include "sas/core/check.h"
#include "sas/io/vessel_loader.h"

namespace sas::io {

namespace {

namespace fs = std::filesystem;

// Where the loading's block and its measured_roll_damping block lie, by line.
struct LoadingBlock {
  std::optional<std::size_t> closing;  // the line of the loading's closing brace
  std::size_t closing_column = 0;
  std::optional<std::size_t> damping_first, damping_last;
};

// Scans protobuf text for the loading_conditions block whose name is `name`, tracking braces
// outside strings and comments.
LoadingBlock find_loading(const std::vector<std::string>& lines, const std::string& name) {
  LoadingBlock found;
  std::vector<std::string> stack;  // the field name of each open block
  bool in_target = false;
  std::size_t damping_depth = 0;
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const std::string& line = lines[l];
    std::string token, last_token;
    bool in_string = false;
    std::string literal;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (in_string) {
        if (c == '\\' && i + 1 < line.size()) {
          literal += line[++i];
        } else if (c == '"') {
          in_string = false;
          // name: "LC" directly inside a loading_conditions block
          if (last_token == "name" && stack.size() == 1 && stack.back() == "loading_conditions" &&
              literal == name && !found.closing)
            in_target = true;
        } else {
          literal += c;
        }
        continue;
      }
      if (c == '#') break;
      if (c == '"') {
        in_string = true;
        literal.clear();
      } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
        token += c;
        continue;
      } else if (c == '{') {
        stack.push_back(token.empty() ? last_token : token);
        if (in_target && stack.size() == 2 && stack.back() == "measured_roll_damping") {
          found.damping_first = l;
          damping_depth = stack.size();
        }
      } else if (c == '}') {
        if (in_target && damping_depth && stack.size() == damping_depth) {
          found.damping_last = l;
          damping_depth = 0;
        }
        if (!stack.empty()) stack.pop_back();
        if (in_target && stack.empty()) {
          found.closing = l;
          found.closing_column = i;
          in_target = false;
        }
      }
      if (!token.empty()) last_token = token;
      token.clear();
    }
  }
  return found;
}

}  // namespace

void write_measured_roll_damping(const std::string& vessel_path, const std::string& loading,
                                 const hull::MeasuredRollDamping& damping,
                                 const std::string& output_path) {
  SAS_THROW_UNLESS(std::isfinite(damping.linear) && damping.linear >= 0.0 &&
                       std::isfinite(damping.quadratic) && damping.quadratic >= 0.0,
                   "write measured roll damping: B1 and B2 must be >= 0, got ", damping.linear,
                   " N m s and ", damping.quadratic, " N m s^2");
  fs::path input(vessel_path);
  if (fs::is_directory(input)) input /= "vessel.pbtxt";
  fs::path output(output_path);
  if (fs::is_directory(output)) output /= "vessel.pbtxt";
  // The hull path is relative to the configuration's folder, so the copy stays beside it.
  SAS_THROW_UNLESS(fs::weakly_canonical(fs::absolute(output).parent_path()) ==
                       fs::weakly_canonical(fs::absolute(input).parent_path()),
                   "write measured roll damping: ", output.string(),
                   " must be in the vessel's folder ", input.parent_path().string(),
                   " (its hull file is named relative to it)");
  std::ifstream in(input);
  SAS_THROW_UNLESS(in.good(), input.string(), ": cannot read the vessel configuration");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  in.close();
  const LoadingBlock block = find_loading(lines, loading);
  SAS_THROW_UNLESS(block.closing, input.string(), ": no loading_conditions block named '", loading,
                   "'");

  // The new block, indented like the loading's fields; it replaces an earlier one.
  std::string source;
  for (char c : damping.source) {
    if (c == '"' || c == '\\') source += '\\';
    source += c;
  }
  char text[160];
  std::vector<std::string> inserted = {"  # written by sas decay --write-loading",
                                       "  measured_roll_damping {"};
  std::snprintf(text, sizeof text, "    linear_N_m_s: %.9g", damping.linear);
  inserted.push_back(text);
  std::snprintf(text, sizeof text, "    quadratic_N_m_s2: %.9g", damping.quadratic);
  inserted.push_back(text);
  inserted.push_back("    source: \"" + source + "\"");
  inserted.push_back("  }");
  std::vector<std::string> out_lines;
  for (std::size_t l = 0; l < lines.size(); ++l) {
    if (block.damping_first && l >= *block.damping_first && l <= *block.damping_last) {
      if (l == *block.damping_first) {
        // Drop our own marker comment above the old block, then put the new one in its place.
        if (!out_lines.empty() && out_lines.back() == inserted.front()) out_lines.pop_back();
        out_lines.insert(out_lines.end(), inserted.begin(), inserted.end());
      }
      continue;
    }
    if (!block.damping_first && l == *block.closing) {
      // Split a line such as `loading_conditions { name: "LC1" ... }` before its brace.
      const std::string before = lines[l].substr(0, block.closing_column);
      if (before.find_first_not_of(" \t") != std::string::npos) out_lines.push_back(before);
      out_lines.insert(out_lines.end(), inserted.begin(), inserted.end());
      out_lines.push_back(lines[l].substr(block.closing_column));
      continue;
    }
    out_lines.push_back(lines[l]);
  }
  const fs::path partial = output.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(partial);
    SAS_THROW_UNLESS(out.good(), "write measured roll damping: cannot write ", partial.string());
    for (const std::string& line : out_lines) out << line << '\n';
    SAS_THROW_UNLESS(out.good(), "write measured roll damping: writing ", partial.string(),
                     " failed");
  }
  try {
    const hull::Vessel check = load_vessel(partial.string());
    SAS_THROW_UNLESS(check.loading(loading).measured_roll_damping.has_value(),
                     "the loading has no measured_roll_damping after the edit");
  } catch (const InputError& e) {
    fs::remove(partial);
    throw InputError(std::string("write measured roll damping: the edited ") + input.string() +
                     " does not load: " + e.what());
  }
  fs::rename(partial, output);
}

}  // namespace sas::io
