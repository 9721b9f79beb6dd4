// polyview contact FRAMES... -o SHEET [--columns N] [--width W]: a contact sheet of a sequence,
// each thumbnail labelled with its file name; written atomically like a rendered frame.
#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "core/input_file.h"
#include "core/error.h"
#include "image/image_io.h"
#include "report/contact_sheet.h"

namespace pv::cli {
namespace {

struct ContactParams {
  std::vector<std::string> frames;
  std::string output;
  int columns = 0;  // 0: ceil(sqrt(frames))
  int width = 240;  // thumbnail width, pixels
};

int run_contact(const ContactParams& p) {
  const std::filesystem::path out(p.output);
  const std::string ext = out.extension().string();
  if (ext != ".png" && ext != ".exr")
    throw InputError("-o", "", "\"" + p.output + "\" is not a .png or .exr file; expected one of those");
  for (const std::string& frame : p.frames)  // every file first: a bad one writes nothing
    require_regular_file(frame, "a frame image");
  // One frame in memory at a time: the first sets the thumbnails' aspect.
  Image frame = read_image(p.frames.front());
  const ContactSheetLayout layout =
      contact_sheet_layout(static_cast<int>(p.frames.size()), p.columns, p.width, frame.width, frame.height);
  Image sheet = blank_contact_sheet(layout);
  for (size_t i = 0; i < p.frames.size(); ++i) {
    if (i > 0) frame = read_image(p.frames[i]);
    place_contact_thumbnail(sheet, layout, static_cast<int>(i), frame,
                            std::filesystem::path(p.frames[i]).filename().string());
  }
  const bool exr = ext == ".exr";
  write_image(sheet, out, exr ? ImageFormat::Exr : ImageFormat::Png, exr ? 16 : 8, ImageMetadata{});
  std::printf("%s\n", p.output.c_str());
  return kExitOk;
}

}  // namespace

Runner add_contact_command(CLI::App& app) {
  auto p = std::make_shared<ContactParams>();
  CLI::App* cmd = app.add_subcommand("contact", "Write a labelled contact sheet of a sequence of frames");
  cmd->add_option("frames", p->frames, "Frames (any image OpenImageIO reads), in sheet order")->required();
  cmd->add_option("-o,--output", p->output, "Contact sheet (.png or .exr)")->required();
  cmd->add_option("--columns", p->columns, "Thumbnails per row (default: ceil(sqrt(frames)))")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--width", p->width, "Thumbnail width in pixels")->check(CLI::Range(16, 4096))->default_val(240);
  return [p] { return run_contact(*p); };
}

}  // namespace pv::cli
