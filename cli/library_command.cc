// spatula library build | check: the library of solved pickup-and-flip
// plans over the grill that plan, trial and run warm-start from
// (planner/plan_library.h).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/options.h"
#include "common/stopwatch.h"
#include "planner/plan_library.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "trials/planner_world.h"

namespace spatula::cli {
namespace {

struct LibraryArgs {
  std::string model = sim::kDefaultModelPath;
  std::string out = planner::kDefaultPlanLibraryPath;
  double step_m = planner::kDefaultLibraryStepM;
  bool force = false;
  planner::PlannerOptions planner;
};

int Fail(const char* command, const std::string& message, int code = 2) {
  std::fprintf(stderr, "spatula library %s: %s\n", command, message.c_str());
  return code;
}

int RunBuild(const LibraryArgs& args) {
  std::string error;
  if (!args.planner.IsValid(&error)) return Fail("build", error);
  PlannerKitchen w;
  if (!LoadPlannerKitchen(args.model, &w, &error)) return Fail("build", error);
  if (!args.force && std::filesystem::exists(args.out)) {
    planner::PlanLibrary existing;
    std::string why;
    if (planner::ReadPlanLibrary(args.out, &existing, &why) &&
        planner::PlanLibraryIsCurrent(existing, w.world, args.planner, w.burger, &why)) {
      std::printf("%s is current (%zu plans); nothing to do (--force rebuilds it)\n", args.out.c_str(),
                  existing.plans.size());
      return 0;
    }
    std::printf("%s: %s; rebuilding\n", args.out.c_str(), why.c_str());
  }
  const std::vector<Eigen::Vector3d> grid = planner::LibraryGrid(w.world, args.step_m, planner::kLibraryInsetM);
  if (grid.empty()) return Fail("build", "the grill region holds no grid point at step " + std::to_string(args.step_m));
  std::printf("planning %zu pickup-and-flips from home, %.3f m apart over the grill ...\n", grid.size(), args.step_m);
  std::fflush(stdout);
  const Stopwatch watch;
  std::vector<std::string> failed;
  const planner::PlanLibrary library = planner::BuildPlanLibrary(w.world, args.planner, w.burger, grid, &failed);
  const double seconds = watch.ElapsedS();
  for (const std::string& f : failed) std::printf("  not kept: %s\n", f.c_str());
  if (library.plans.empty()) return Fail("build", "no location could be planned", 1);
  if (!planner::WritePlanLibrary(args.out, library, &error)) return Fail("build", error, 1);
  std::printf("wrote %s: %zu plans (%zu failed) in %.1f s, %.1f MB\n", args.out.c_str(), library.plans.size(),
              failed.size(), seconds, std::filesystem::file_size(args.out) / 1e6);
  return 0;
}

int RunCheck(const LibraryArgs& args) {
  std::string error;
  if (!args.planner.IsValid(&error)) return Fail("check", error);
  PlannerKitchen w;
  if (!LoadPlannerKitchen(args.model, &w, &error)) return Fail("check", error);
  planner::PlanLibrary library;
  if (!planner::ReadPlanLibrary(args.out, &library, &error)) return Fail("check", error, 1);
  std::string why;
  const bool current = planner::PlanLibraryIsCurrent(library, w.world, args.planner, w.burger, &why);
  std::printf("%s: %zu plans; %s\n", args.out.c_str(), library.plans.size(), why.c_str());
  return current ? 0 : 1;
}

void AddCommonOptions(CLI::App* cmd, LibraryArgs* args, const char* file_help) {
  cmd->add_option("--out,--library", args->out, file_help)->capture_default_str();
  cmd->add_option("--model", args->model, "MJCF world")->capture_default_str();
  AddCostOptions(cmd, &args->planner);
  AddFlipMaxHeightOption(cmd, &args->planner);
}

}  // namespace

bool LoadPlannerKitchen(const std::string& path, PlannerKitchen* out, std::string* error) {
  out->model = sim::LoadModelFromFile(path, error);
  sim::KitchenLayout layout;
  if (!out->model || !sim::ResolveKitchenLayout(out->model.get(), path, &layout, error) ||
      !trials::MakePlannerWorld(out->model.get(), layout, &out->world, error)) {
    return false;
  }
  out->burger = trials::BurgerParamsFromModel(out->model.get());
  return true;
}

void AddPlanLibraryOptions(CLI::App* command, PlanLibraryArgs* args) {
  command->add_option("--library", args->path, "plan library to warm-start from, when present and current")
      ->capture_default_str();
  command->add_flag("--no-library", args->off, "plan cold, without the plan library");
}

namespace {

// False, with the note, when the command is to plan cold anyway.
bool LibraryWanted(const PlanLibraryArgs& args, std::string* note) {
  if (args.off) {
    *note = "plan library: off (--no-library); planning cold";
    return false;
  }
  if (!std::filesystem::exists(args.path)) {
    *note = "plan library: " + args.path + " is not there (spatula library build makes it); planning cold";
    return false;
  }
  return true;
}

}  // namespace

std::shared_ptr<const planner::PlanLibrary> LoadPlanLibrary(const PlanLibraryArgs& args, const std::string& model_path,
                                                            const planner::PlannerOptions& options, std::string* note) {
  if (!LibraryWanted(args, note)) return nullptr;
  PlannerKitchen w;
  std::string error;
  if (!LoadPlannerKitchen(model_path, &w, &error)) {
    *note = "plan library: not used, " + error + "; planning cold";
    return nullptr;
  }
  return LoadPlanLibrary(args, w.world, w.burger, options, note);
}

std::shared_ptr<const planner::PlanLibrary> LoadPlanLibrary(const PlanLibraryArgs& args,
                                                            const planner::PlannerWorld& world,
                                                            const planner::BurgerParams& burger,
                                                            const planner::PlannerOptions& options, std::string* note) {
  if (!LibraryWanted(args, note)) return nullptr;
  auto library = std::make_shared<planner::PlanLibrary>();
  std::string error;
  if (!planner::ReadPlanLibrary(args.path, library.get(), &error)) {
    *note = "plan library: not used, " + error + "; planning cold";
    return nullptr;
  }
  std::string why;
  if (!planner::PlanLibraryIsCurrent(*library, world, options, burger, &why)) {
    *note = "plan library: " + args.path + " not used, " + why + " (spatula library build --force rebuilds it); planning cold";
    return nullptr;
  }
  *note = "plan library: " + args.path + " (" + std::to_string(library->plans.size()) + " plans); warm starts";
  return library;
}

void AddLibraryCommand(CLI::App* app, int* exit_code) {
  CLI::App* library = app->add_subcommand("library", "The library of solved plans that plan, trial and run warm-start from");
  library->require_subcommand(1);

  auto build = std::make_shared<LibraryArgs>();
  CLI::App* b = library->add_subcommand("build", "Plan pickup-and-flips over a grid of the grill and write the library");
  AddCommonOptions(b, build.get(), "library file to write");
  b->add_option("--step", build->step_m, "grid spacing over the grill, m")
      ->check(CLI::Range(0.02, 0.5))
      ->capture_default_str();
  b->add_flag("--force", build->force, "rebuild even if the file is current");
  b->callback([build, exit_code] { *exit_code = RunBuild(*build); });

  auto check = std::make_shared<LibraryArgs>();
  CLI::App* c = library->add_subcommand("check", "Whether a library was built for this model and these options");
  AddCommonOptions(c, check.get(), "library file to check");
  c->callback([check, exit_code] { *exit_code = RunCheck(*check); });
}

}  // namespace spatula::cli
