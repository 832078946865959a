// Reading an environment in any of the forms it comes in (issue 4):
//   a lat-long map, a sphere map, or a cube map as one image W x 6W
//   (OpenEXR's), as six files named by a pattern whose % stands for
//   +X, -X, +Y, -Y, +Z, -Z (exrenvmap's), or as a horizontal or vertical
//   cross (envmap.h draws them).
// The form comes from --input-layout, else the name (a % is six files), else
// the file's envmap attribute (OpenImageIO's textureformat), else the aspect
// ratio: 2:1 lat-long, 1:6 cube, 4:3 horizontal cross, 3:4 vertical cross,
// 1:1 sphere map; a guess is warned about (EnvironmentInput::warnings), and
// louder when the parts the form leaves empty are not.
#pragma once

#include "texkit/env/envmap.h"
#include "texkit/core/image.h"
#include "texkit/io/imageio.h"

#include "texkit/core/spec.h"

#include <string>
#include <vector>

namespace texkit {

enum class EnvForm { LatLong, Sphere, Cube, HorizontalCross, VerticalCross };
inline constexpr Word<EnvForm> kEnvFormWords[] = {{EnvForm::LatLong, "latlong"},
                                                  {EnvForm::Sphere, "sphere"},
                                                  {EnvForm::Cube, "cube"},
                                                  {EnvForm::HorizontalCross, "hcross"},
                                                  {EnvForm::VerticalCross, "vcross"}};


// The form one file holds, from its attributes, else its aspect ratio
// (guessed_from: "4:3", ...; "" when an attribute says). Throws
// Error(path, ...) when neither says.
struct DetectedForm {
    EnvForm form = EnvForm::LatLong;
    std::string guessed_from;
};
DetectedForm detect_form(const ImageSpec& spec, const std::string& path);

// A cross (w, h = 4N x 3N or 3N x 4N) as a cube image N x 6N, and back:
// the same texels, moved (and turned where envmap.h says).
Image cube_from_cross(const Image& cross, CrossLayout layout);
Image cross_from_cube(const Image& cube, CrossLayout layout);

struct EnvironmentInput {
    Image image;                     // linear; a cube is N x 6N whatever the form
    EnvLayout layout = EnvLayout::LatLong;
    EnvForm form = EnvForm::LatLong;
    std::vector<std::string> files;  // what was read
    std::string view;                // a sphere map's texkit:view ("" = the default)
    std::string datetime;            // the DateTime its (first) file records, "" for none
    // One line each (no tool prefix): a form guessed from the shape, a
    // recorded kind or layout that is not what the file is read as.
    std::vector<std::string> warnings;
};

// Reads INPUT (a file or a % pattern), each file a RunInput (inputs.h) read
// with ro. form_word: "" to detect, or one of kEnvFormWords. cube_only refuses lat-long and sphere maps (cubemap2sphere).
// Throws Error(file, ...) naming the file at fault, UsageError for a bad
// form_word.
// layout_hint ends a guessed form's warning: what the user can do.
EnvironmentInput read_environment(const std::string& input, const std::string& form_word,
                                  bool cube_only, const ColorConfig& config,
                                  const ReadOptions& ro,
                                  const std::string& layout_hint = "name the form with --input-layout");

}  // namespace texkit
