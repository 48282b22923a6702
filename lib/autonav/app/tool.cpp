// SPDX-License-Identifier: MIT
#include "autonav/app/tool.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <new>
#include <sstream>

#include "autonav/app/checks.h"
#include "autonav/core/cleanup.h"
#include "autonav/core/format.h"
#include "autonav/io/files.h"
#include "autonav/io/stats_json.h"

namespace autonav::app {

Tool::Tool(std::string name, std::string description, std::string examples, std::string exit1,
           std::string exit3)
    : name_(std::move(name)), app_(std::move(description), name_) {
  app_.set_version_flag("--version", name_ + " (autonav) " AUTONAV_VERSION);
  app_.add_flag("-q,--quiet", quiet_, "Print errors only");
  app_.add_flag("-v,--verbose", verbose_, "Print more detail");
  app_.add_option("--stats", stats_path_, "Write run statistics as JSON to this file");
  std::string footer = "\ne.g.:\n" + examples + "\nExit status:\n  0  success\n";
  if (!exit1.empty()) footer += "  1  " + exit1 + "\n";
  footer += "  2  bad usage or bad input (one line on stderr names the file and line)\n";
  if (!exit3.empty()) footer += "  3  " + exit3 + "\n";
  footer += "\nSee also: an-analyze an-encode an-solve an-extract an-check an-render (README.md)\n";
  app_.footer(footer);
}

void Tool::AddMapLimit(CLI::App* app) {
  (app != nullptr ? app : &app_)
      ->add_option("--max-cells", max_cells_,
                   "Refuse maps of more cells than this (before reading their pixels)")
      ->capture_default_str()
      ->check(AtLeast(1));
}

namespace {

// Options whose values have a meaning of their own beyond the common range: a time limit may be
// any positive number of seconds, or inf (no limit).
bool OwnRange(const std::string& name) { return name == "--timeout"; }

// Every FLOAT option given, in the common range (app/checks.h).
void CheckNumericOptions(const CLI::App& app) {
  for (const CLI::Option* option : app.get_options()) {
    if (option->count() == 0 || option->get_type_name().rfind("FLOAT", 0) != 0) continue;
    const std::string name = option->get_name(false, true);
    if (OwnRange(name)) continue;
    for (const std::string& text : option->results())
      if (std::string error = CommonRangeError(name, text); !error.empty())
        throw core::UsageError(error);
  }
  for (const CLI::App* sub : app.get_subcommands({}))
    if (sub->parsed()) CheckNumericOptions(*sub);
}

}  // namespace

int Tool::Run(int argc, char** argv, const std::function<core::ExitCode()>& body) {
  try {
    app_.parse(argc, argv);
    CheckNumericOptions(app_);
  } catch (const CLI::CallForHelp&) {
    std::cout << app_.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app_.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion&) {
    std::cout << app_.version() << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << name_ << ": error: " << OneLine(e.what()) << " (see --help)\n";
    return static_cast<int>(core::ExitCode::kBadInput);
  } catch (const core::Error& e) {
    std::cerr << name_ << ": error: " << OneLine(e.what()) << "\n";
    return static_cast<int>(e.code());
  }
  // An interrupted run removes its temporaries (and kills its children) before it ends.
  core::InstallSignalCleanup();
  // Every output of the run is renamed into place at the end, together, or none is.
  io::OutputBatch outputs;
  try {
    if (!stats_path_.empty()) stats_out_.emplace(stats_path_);
    core::ExitCode code = body();
    CommitStats();
    outputs.Commit();
    return static_cast<int>(code);
  } catch (const core::Error& e) {
    std::cerr << name_ << ": error: " << OneLine(e.what()) << "\n";
    if (e.code() != core::ExitCode::kBadInput) {
      try {
        CommitStats();  // a solver without an answer still ran: its statistics stay
        outputs.Commit();
      } catch (const core::Error&) {
        // the first error is the one reported
      }
    }
    return static_cast<int>(e.code());
  } catch (const std::bad_alloc&) {
    std::cerr << name_ << ": error: out of memory\n";
    return static_cast<int>(core::ExitCode::kNoAnswer);
  } catch (const std::exception& e) {
    std::cerr << name_ << ": error: internal error: " << OneLine(e.what()) << "\n";
    return static_cast<int>(core::ExitCode::kBadInput);
  }
}

void Tool::CheckPaths(const std::vector<io::NamedPath>& inputs,
                      std::vector<io::NamedPath> outputs) const {
  outputs.push_back({"--stats", stats_path_});
  io::CheckDistinctPaths(inputs, outputs);
}

void Tool::Info(const std::string& line) const {
  if (!quiet_) std::cerr << name_ << ": " << line << "\n";
}

void Tool::Warn(const std::string& line) const {
  if (!quiet_) std::cerr << name_ << ": warning: " << line << "\n";
}

void Tool::WriteStats(const core::Stats& stats) const {
  if (stats_path_.empty()) return;
  std::ostringstream json;
  io::WriteStatsJson(json, stats);
  stats_json_ = json.str();
  stats_written_ = true;
}

void Tool::CommitStats() {
  if (!stats_out_ || !stats_written_) return;
  stats_out_->stream() << stats_json_;
  stats_out_->Commit();
}

namespace {

// The length of the UTF-8 sequence of 2 to 4 bytes that starts at text[i]; 0 when there is none.
size_t Utf8Length(const std::string& text, size_t i) {
  const unsigned char c = text[i];
  const size_t n = c >= 0xc2 && c <= 0xdf   ? 2
                   : c >= 0xe0 && c <= 0xef ? 3
                   : c >= 0xf0 && c <= 0xf4 ? 4
                                            : 0;
  if (n == 0 || i + n > text.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    if ((static_cast<unsigned char>(text[i + k]) & 0xc0) != 0x80) return 0;
  }
  return n;
}

}  // namespace

std::string OneLine(const std::string& message) {
  constexpr size_t kMaxLength = 1000;
  std::string line;
  for (size_t i = 0; i < message.size(); ++i) {
    const unsigned char c = message[i];
    if (line.size() >= kMaxLength) {
      line += "...";
      break;
    }
    const size_t utf8 = c >= 0x80 ? Utf8Length(message, i) : 0;
    if (utf8 > 0) {
      line.append(message, i, utf8);  // a file name or a quoted word in another script
      i += utf8 - 1;
    } else if (c >= 0x20 && c < 0x7f) {
      line += static_cast<char>(c);
    } else if (c == '\r' || c == '\n' || c == '\t') {
      line += c == '\r' ? "\\r" : c == '\n' ? "\\n" : "\\t";
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      line += hex;
    }
  }
  return line;
}

std::vector<std::pair<std::string, std::string>> ParamPairs(const std::vector<std::string>& texts) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const std::string& p : texts) {
    size_t eq = p.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw core::UsageError("--param: expected KEY=VALUE, got '" + p + "'");
    }
    pairs.emplace_back(p.substr(0, eq), p.substr(eq + 1));
  }
  return pairs;
}

core::Vec2 ParsePoint(const std::string& text, const std::string& option) {
  double v[2];
  if (!core::ParseNumberList(text, 2, v)) {
    throw core::UsageError(option + ": expected X,Y in metres, got '" + text + "'");
  }
  return {v[0], v[1]};
}

}  // namespace autonav::app
