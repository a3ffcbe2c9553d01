// Draws keypoints on a gray image as an RGB picture, for people to look at.
#ifndef FASTCORNER_CLI_OVERLAY_HPP
#define FASTCORNER_CLI_OVERLAY_HPP

#include <cstdint>
#include <memory>
#include <vector>

#include "fastcorner/fastcorner.hpp"

namespace fastcorner::cli {

// Returns width * height * 3 bytes (null when out of memory): the gray image, darkened a
// little so the marks stand out, with each keypoint drawn as the 16-pixel ring of radius 3
// (the FAST circle itself) in green and its centre in red.
std::unique_ptr<std::uint8_t[]> draw_overlay(const ImageView& gray,
                                             const std::vector<Keypoint>& keypoints);

}  // namespace fastcorner::cli

#endif  // FASTCORNER_CLI_OVERLAY_HPP
