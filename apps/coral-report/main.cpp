/// coral-report: runs the variants of a comparison study (in parallel, skipping those
/// whose inputs did not change) and writes the report bundle.
#include <thread>

#include "common/tool.hpp"
#include "coral/core/error.hpp"
#include "study_run.hpp"

namespace po = boost::program_options;

int main(int argc, char** argv) {
  coral::app::ToolInfo info;
  info.name = "coral-report";
  info.synopsis = "comparison studies: run the variants of STUDY.yaml and write the report bundle";
  info.description =
      "CASE is a study file (see doc/drafts/coral-report.md): a base case, variants (--set overrides, case files,\n"
      "tools, matrices of them) and what to compare. Without --list-variants/--variant/--collect, runs every\n"
      "variant that is not done (in parallel, -j), skipping those whose inputs are unchanged (hash of the\n"
      "resolved case text, tool, arguments, tool binary size and mtime), then writes to the output folder\n"
      "(default: the study name):\n"
      "  report.html   self-contained report (figures embedded as PNG, tables as HTML)\n"
      "  report.md     the same in Markdown (figures linked)\n"
      "  figures/      every figure as PNG and SVG       tables/  every table as CSV\n"
      "  summary.json  every number of the tables (as printed), variant status, hashes, commands\n"
      "  study.yaml    copy of the study file            study.log  what was run or skipped, when\n"
      "  variants/<name>/  case.yaml (case with overrides applied), command.txt, log.txt, variant.json, out/\n"
      "The tools (coral-rao, coral-sim, ...) are the ones beside coral-report's executable (or --tool-dir).\n"
      "For clusters: --list-variants, then --variant K per array task, then --collect\n"
      "(templates/slurm_study_array.sh). --set applies to the study file itself.\n"
      "Exit code 2: a variant failed or the report is incomplete (the report says what is missing).";
  coral::app::StudyRunOptions opt;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  int code = 0;
  const int rc = coral::app::run_tool(
      argc, argv, info,
      [&](po::options_description& o) {
        o.add_options()("jobs,j", po::value<unsigned>()->default_value(cores),
                        "variants run at the same time (default: the machine's cores)")(
            "list-variants", "print index, name, tool and status of every variant (tab-separated) and exit")(
            "variant", po::value<std::string>(), "run only variant K (1-based index or name) into the study folder")(
            "collect", "build the report from the finished variants; run nothing")(
            "force", "run variants even when their inputs are unchanged")("no-plots", "skip the figures")(
            "tool-dir", po::value<std::string>()->default_value(""),
            "folder of the coral-* tools (default: beside coral-report)");
      },
      [&](const coral::app::CommonOptions& common, const po::variables_map& vm) {
        opt.jobs = vm["jobs"].as<unsigned>();
        if (opt.jobs < 1) throw coral::InputError({"--jobs", 0, ""}, "must be >= 1");
        opt.list = vm.count("list-variants") > 0;
        if (vm.count("variant")) opt.variant = vm["variant"].as<std::string>();
        opt.collect = vm.count("collect") > 0;
        opt.force = vm.count("force") > 0;
        opt.plots = vm.count("no-plots") == 0;
        opt.tool_dir = vm["tool-dir"].as<std::string>();
        opt.output_given = !vm["output"].defaulted();
        if ((opt.list ? 1 : 0) + (opt.variant.empty() ? 0 : 1) + (opt.collect ? 1 : 0) > 1)
          throw coral::InputError({"--list-variants/--variant/--collect", 0, ""}, "give at most one of them");
        code = coral::app::run_study(common, opt);
      });
  return rc != 0 ? rc : code;
}
