#include "batch/job_plan.h"

#include <filesystem>
#include <map>
#include <set>

#include "batch/frame_list.h"
#include "batch/output_pattern.h"
#include "core/error.h"
#include "core/resource_limits.h"
#include "render/scene_structure.h"

namespace pv {
namespace {

Scene with_output_option(Scene scene, const std::string& output_option) {
  if (!output_option.empty()) {
    scene.output.path = output_option;
    check_output_path(scene.output, false, "-o", "");
  }
  return scene;
}

std::vector<int> job_frames(const JobOptions& options, const Animation& animation) {
  if (options.frames_given || !options.frames.empty()) return parse_frame_list(options.frames);
  std::vector<int> frames;
  if (!animation.present) return {0};
  for (int f = animation.start; f <= animation.end; ++f) frames.push_back(f);
  return frames;
}

// A scene's own output path (no -o) comes from whoever wrote the scene, who may not be whoever
// runs it (a farm submission): it must stay under the working directory. -o, the operator's
// choice, may name any folder.
void check_scene_output_path(const std::string& path, const std::string& scene_file) {
  const std::filesystem::path p(path);
  bool up = false;
  for (const auto& part : p) up = up || part == "..";
  if (p.is_absolute() || up)
    throw InputError(scene_file, "/output/path",
                     "\"" + path +
                         "\" leaves the working directory; expected a relative path without \"..\": "
                         "a scene's own output path must stay under it (give -o to write elsewhere)");
}

// The text check above cannot see a symbolic link inside the working directory that leads out
// of it ("out -> /etc"): the real location of the folder an output is written into (of its
// deepest part that exists; the rest is made by polyview, without links) must be under the real
// working directory too. Each folder is checked once.
void check_scene_output_folder(const std::string& output, const std::string& scene_file,
                               std::set<std::filesystem::path>& checked) {
  namespace fs = std::filesystem;
  fs::path existing = fs::path(output).parent_path();
  if (!checked.insert(existing).second) return;
  std::error_code ec;
  while (!existing.empty() && fs::symlink_status(existing, ec).type() == fs::file_type::not_found)
    existing = existing.parent_path();
  const fs::path real = fs::canonical(existing.empty() ? fs::path(".") : existing, ec);
  const fs::path cwd = fs::canonical(fs::current_path(), ec);
  const fs::path inside = ec ? fs::path() : real.lexically_relative(cwd);
  if (ec || inside.empty() || *inside.begin() == "..")
    throw InputError(scene_file, "/output/path",
                     "\"" + output + "\" leaves the working directory through " +
                         (ec ? "a symbolic link to nothing (" + existing.string() + ")"
                             : "a symbolic link: " + existing.string() + " is " + real.string()) +
                         "; expected a folder under the working directory: a scene's own output path must stay "
                         "under it (give -o to write elsewhere)");
}

}  // namespace

Scene item_scene(const JobPlan& plan, const JobItem& item) {
  return with_output_option(frame_scene(plan.combos[item.combo], item.frame), plan.output_option);
}

Scene combo_base_scene(const JobPlan& plan, size_t combo) {
  const SceneSource& source = plan.combos[combo];
  return with_output_option(frame_scene(source, source.animation.start), plan.output_option);
}

namespace {

// The sweeps of --sweep, their combinations held to the job_items limit (a typo must not plan
// for hours).
std::vector<Sweep> parse_sweeps(const JobOptions& options, long long max_items) {
  std::vector<Sweep> sweeps;
  double combinations = 1.0;
  for (const std::string& text : options.sweeps) {
    sweeps.push_back(parse_sweep(text));
    combinations *= static_cast<double>(sweeps.back().values.size());
  }
  if (combinations > static_cast<double>(max_items))
    throw InputError("", "--sweep",
                     "makes " + std::to_string(static_cast<long long>(combinations)) + " combinations, more than " +
                         limit_text("job_items", max_items) + "; or split the sweep");
  return sweeps;
}

SceneSource load_base_source(const JobOptions& options, const std::vector<ValueOverride>& overrides) {
  SceneSource base = options.document.is_null()
                         ? load_scene_source(options.scene, overrides)
                         : scene_source_from_document(options.scene, std::filesystem::path(options.scene).parent_path(),
                                                      options.document, overrides);
  base.output_option = options.output;  // every frame is validated for the format it is written in
  return base;
}

// What planning the items of every combination shares: the sweeps, the names they give outputs,
// and what is already planned (to find two items writing one file).
struct ItemPlanning {
  const JobOptions& options;
  const std::vector<Sweep>& sweeps;
  std::map<std::string, size_t> writers;            // output -> item
  std::set<std::filesystem::path> checked_folders;  // by check_scene_output_folder
};

// The items of combination c: one per frame, each validated, named and checked for collisions.
void plan_combo_items(JobPlan& plan, size_t c, const std::vector<int>& frames, OutputNameValues names,
                      ItemPlanning& planning) {
  const JobOptions& options = planning.options;
  const bool own_path = options.output.empty();
  const std::string structure = scene_structure(combo_base_scene(plan, c));
  for (int frame : frames) {
    JobItem item{c, frame, "", ""};
    const Scene scene = item_scene(plan, item);  // validates the frame
    if (scene_structure(scene) != structure)
      throw InputError(options.scene, "/animation",
                       "frame " + std::to_string(frame) +
                           " changes what is loaded (meshes, output size or format, camera or widget counts); "
                           "expected the same at every frame (a --sweep can change them)");
    names.frame = frame;
    const std::string pattern = own_path ? scene.output.path : options.output;
    if (own_path) check_scene_output_path(pattern, options.scene);
    item.output = expand_output_pattern(pattern, names, own_path ? options.scene + ": /output/path" : "-o");
    if (own_path) check_scene_output_folder(item.output, options.scene, planning.checked_folders);
    item.scene_hash = scene.hash;
    if (const auto [at, fresh] = planning.writers.emplace(item.output, plan.items.size()); !fresh) {
      const JobItem& other = plan.items[at->second];
      const bool swept = !planning.sweeps.empty();
      throw InputError(
          "", own_path ? "/output/path" : "-o",
          "\"" + pattern + "\" names the same file \"" + item.output + "\" for frame " + std::to_string(other.frame) +
              (swept ? " of sweep " + plan.combo_sweep[other.combo].dump() : "") + " and frame " +
              std::to_string(frame) + (swept ? " of sweep " + plan.combo_sweep[c].dump() : "") +
              "; expected a name per item: add #### or {frame}" + (swept ? " and {sweep}" : "") + " to it");
    }
    plan.items.push_back(std::move(item));
  }
}

}  // namespace

JobPlan plan_job(const JobOptions& options) {
  JobPlan plan;
  plan.scene_file = options.scene;
  plan.output_option = options.output;
  std::vector<ValueOverride> overrides;
  for (const std::string& text : options.overrides) overrides.push_back(parse_override(text));
  const long long max_items = resource_limits().job_items;
  const std::vector<Sweep> sweeps = parse_sweeps(options, max_items);
  const SceneSource base = load_base_source(options, overrides);
  const std::string scene_name = std::filesystem::path(options.scene).stem().string();
  ItemPlanning planning{options, sweeps, {}, {}};
  for (const std::vector<ValueOverride>& combo : sweep_combinations(sweeps)) {
    plan.combos.push_back(with_overrides(base, combo));
    OutputNameValues names{0, scene_name, {}};
    nlohmann::json sweep_json = nlohmann::json::object();
    for (size_t s = 0; s < combo.size(); ++s) {
      names.sweep.emplace_back(sweeps[s].name, sweep_value_name(sweeps[s], combo[s].value));
      sweep_json[combo[s].pointer] = combo[s].value;
    }
    plan.combo_sweep.push_back(sweep_json);
    const size_t c = plan.combos.size() - 1;
    const std::vector<int> frames = job_frames(options, plan.combos[c].animation);
    if (c == 0) plan.frames = frames;
    if (static_cast<double>(plan.combos.size()) * static_cast<double>(frames.size()) > static_cast<double>(max_items))
      throw InputError("", "--frames",
                       "with the sweeps makes " + std::to_string(plan.combos.size() * frames.size()) +
                           " items, more than " + limit_text("job_items", max_items) + "; or split the job");
    plan_combo_items(plan, c, frames, names, planning);
  }
  return plan;
}

}  // namespace pv
