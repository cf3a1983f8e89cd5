// SPDX-License-Identifier: GPL-3.0-or-later
// Float images as OpenEXR files, through OpenEXR's general interface (Header,
// Channel(FLOAT), FrameBuffer, Slice). Scan lines run top to bottom: row 0 is
// the top of the image.
#pragma once

#include <string>
#include <vector>

namespace fpo::gen::analysis {

struct ExrChannel {
  std::string name;           // e.g. "Y", or "box.Y" for a layer
  std::vector<float> values;  // width * height, row-major from the top row
};

struct ExrImage {
  int width = 0;
  int height = 0;
  std::vector<ExrChannel> channels;

  // The channel of that name; throws std::out_of_range if there is none.
  const ExrChannel& channel(const std::string& name) const;
};

// Writes every channel as FLOAT, ZIP-compressed (lossless). Throws
// std::invalid_argument for an empty image, a channel of the wrong size or a
// repeated name, and std::runtime_error naming the file when OpenEXR fails.
void write_exr(const std::string& path, const ExrImage& image);

// Reads every channel of a scan-line or tiled file as FLOAT over its data
// window, in OpenEXR's channel order (sorted by name). Throws
// std::runtime_error naming the file when OpenEXR fails.
ExrImage read_exr(const std::string& path);

}  // namespace fpo::gen::analysis
