#pragma once
/// coral-report's runner: plans the variants of a study (resolved case text and inputs
/// hash), runs the missing ones as child processes in parallel, records each in its
/// folder (<dir>/variants/<name>/: case.yaml, command.txt, log.txt, variant.json, out/)
/// and builds the report bundle from the finished ones.
#include <filesystem>
#include <string>

#include "common/tool.hpp"

namespace coral::app {

struct StudyRunOptions {
  unsigned jobs = 1;              ///< parallel child processes
  bool list = false;              ///< --list-variants
  std::string variant;            ///< --variant K (index from 1 or name); empty = all
  bool collect = false;           ///< --collect: report from finished variants, run nothing
  bool force = false;             ///< run even unchanged variants
  bool plots = true;              ///< draw the figures
  std::filesystem::path tool_dir; ///< where the coral-* tools are (default: beside coral-report)
  bool output_given = true;       ///< false: -o defaulted, the folder is named after the study
};

/// Runs the study; returns the exit code (0 ok/complete, 1 bad input, 2 a variant failed
/// or the report is incomplete).
int run_study(const CommonOptions& common, const StudyRunOptions& opt);

}  // namespace coral::app
