// Finding a golden folder's cases and the files each needs.
#include "report/golden_cases.h"

#include <algorithm>

#include "core/error.h"
#include "core/input_file.h"

namespace pv {

std::vector<GoldenCase> find_golden_cases(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(dir.string(), "", "no such folder; expected a golden folder like tests/golden");
  std::vector<GoldenCase> cases;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    const fs::path folder = entry.path();
    if (!entry.is_directory() || !fs::is_regular_file(folder / "scene.json")) continue;
    GoldenCase c;
    c.name = folder.filename().string();
    c.scene = folder / "scene.json";
    for (const char* name : {"reference.png", "reference.exr"})
      if (c.reference.empty() && fs::is_regular_file(folder / name)) c.reference = folder / name;
    if (c.reference.empty())
      throw InputError(folder.string(), "", "has no reference.png or reference.exr; expected one beside scene.json");
    c.tolerance = folder / "tolerance";
    if (const std::string why = not_a_regular_file(c.tolerance); !why.empty())
      throw InputError(
          c.tolerance.string(), "",
          (why == "file not found" ? std::string("missing") : why) +
              "; expected a regular file of the case's compare options, e.g. --fail 0.1 --failpercent 0.5");
    cases.push_back(std::move(c));
  }
  if (cases.empty())
    throw InputError(dir.string(), "",
                     "holds no case; expected subfolders with scene.json, a reference image and a tolerance file");
  std::sort(cases.begin(), cases.end(), [](const GoldenCase& a, const GoldenCase& b) { return a.name < b.name; });
  return cases;
}

}  // namespace pv
