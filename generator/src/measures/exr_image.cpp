// SPDX-License-Identifier: GPL-3.0-or-later
#include "measures/exr_image.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

#include <cstddef>
#include <set>
#include <stdexcept>

namespace fpo::gen::analysis {
const ExrChannel& ExrImage::channel(const std::string& name) const {
  for (const ExrChannel& c : channels)
    if (c.name == name) return c;
  throw std::out_of_range("EXR image has no channel '" + name + "'");
}

void write_exr(const std::string& path, const ExrImage& image) {
  if (image.width <= 0 || image.height <= 0 || image.channels.empty())
    throw std::invalid_argument("EXR image '" + path + "': empty");
  const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  std::set<std::string> names;
  for (const ExrChannel& c : image.channels) {
    if (c.values.size() != pixels)
      throw std::invalid_argument("EXR image '" + path + "': channel '" + c.name + "' has " +
                                  std::to_string(c.values.size()) + " values, not " + std::to_string(pixels));
    if (c.name.empty() || !names.insert(c.name).second)
      throw std::invalid_argument("EXR image '" + path + "': empty or repeated channel name '" + c.name + "'");
  }
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    Imf::FrameBuffer frame;
    for (const ExrChannel& c : image.channels) {
      header.channels().insert(c.name, Imf::Channel(Imf::FLOAT));
      // Make() places the buffer's first value at the data window's corner.
      frame.insert(c.name, Imf::Slice::Make(Imf::FLOAT, c.values.data(), header.dataWindow()));
    }
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(image.height);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write EXR file '" + path + "': " + e.what());
  }
}

ExrImage read_exr(const std::string& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    ExrImage image;
    image.width = window.max.x - window.min.x + 1;
    image.height = window.max.y - window.min.y + 1;
    const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    const Imf::ChannelList& list = file.header().channels();
    for (auto it = list.begin(); it != list.end(); ++it)
      image.channels.push_back({it.name(), std::vector<float>(pixels)});
    Imf::FrameBuffer frame;
    for (ExrChannel& c : image.channels) frame.insert(c.name, Imf::Slice::Make(Imf::FLOAT, c.values.data(), window));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    return image;
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read EXR file '" + path + "': " + e.what());
  }
}

}  // namespace fpo::gen::analysis
