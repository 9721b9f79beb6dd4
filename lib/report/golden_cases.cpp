// Finding a golden folder's cases and the files each needs.
#include "report/golden_cases.h"

#include <algorithm>
#include <fstream>

#include "core/error.h"
#include "core/input_file.h"

namespace pv {
namespace {

namespace fs = std::filesystem;

// A small text file's content without surrounding white space ("" when it cannot be read).
std::string read_trimmed(const fs::path& path) {
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

// The case's scene: <folder>/scene.json, else the path written in <folder>/scene.
fs::path case_scene(const fs::path& folder) {
  std::error_code ec;
  const fs::path own = folder / "scene.json", named = folder / "scene";
  if (fs::is_regular_file(own, ec)) return own;
  if (fs::is_symlink(own, ec))
    throw InputError(
        own.string(), "",
        "is a link to \"" + fs::read_symlink(own, ec).string() + "\", which does not exist; expected a scene file");
  if (!fs::exists(named, ec))
    throw InputError(folder.string(), "",
                     "is not a golden case: no scene.json and no `scene` file; expected a case folder with its "
                     "scene, a reference image and a tolerance file");
  const std::string text = read_trimmed(named);
  if (text.empty() || text.find('\n') != std::string::npos)
    throw InputError(named.string(), "line 1", "expected one line: the path of the case's scene file");
  const fs::path scene = fs::path(text).is_absolute() ? fs::path(text) : (folder / text).lexically_normal();
  if (!fs::is_regular_file(scene, ec))
    throw InputError(named.string(), "line 1",
                     "names \"" + text + "\" (" + scene.string() +
                         "), which is not a file; expected a scene path relative to the case folder");
  return scene;
}

GoldenCase read_case(const fs::path& folder) {
  std::error_code ec;
  GoldenCase c;
  c.name = folder.filename().string();
  c.scene = case_scene(folder);
  for (const char* name : {"reference.png", "reference.exr"})
    if (c.reference.empty() && fs::is_regular_file(folder / name, ec)) c.reference = folder / name;
  if (c.reference.empty())
    throw InputError(folder.string(), "", "has no reference.png or reference.exr; expected one beside its scene");
  c.tolerance = folder / "tolerance";
  if (const std::string why = not_a_regular_file(c.tolerance); !why.empty())
    throw InputError(
        c.tolerance.string(), "",
        (why == "file not found" ? std::string("missing") : why) +
            "; expected a regular file of the case's compare options, e.g. --fail 0.1 --failpercent 0.5");
  if (fs::exists(folder / "frame", ec)) {
    c.frames = read_trimmed(folder / "frame");
    if (c.frames.empty() || c.frames.find_first_not_of("0123456789") != std::string::npos)
      throw InputError((folder / "frame").string(), "line 1", "expected one frame number");
  }
  return c;
}

}  // namespace

std::vector<GoldenCase> find_golden_cases(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(dir.string(), "", "no such folder; expected a golden folder like tests/golden");
  std::vector<GoldenCase> cases;
  fs::directory_iterator it(dir, ec);
  if (ec) throw InputError(dir.string(), "", "cannot be read (" + ec.message() + "); expected a readable folder");
  for (const fs::directory_entry& entry : it) {
    const fs::path folder = entry.path();
    if (!entry.is_directory(ec) || folder.filename().string().rfind('.', 0) == 0) continue;
    fs::directory_iterator probe(folder, ec);
    if (ec)
      throw InputError(folder.string(), "", "cannot be read (" + ec.message() + "); expected a readable case folder");
    cases.push_back(read_case(folder));
  }
  if (cases.empty())
    throw InputError(dir.string(), "",
                     "holds no case; expected subfolders with a scene, a reference image and a tolerance file");
  std::sort(cases.begin(), cases.end(), [](const GoldenCase& a, const GoldenCase& b) { return a.name < b.name; });
  return cases;
}

}  // namespace pv
