#pragma once
// Samples a rotated rectangle of an RGB image into a square float tensor (NHWC, RGB in [0,1]),
// the input of the palm and landmark models. Plain bilinear interpolation, no allocation.
//
// Pixel convention: coordinates are continuous with pixel k covering [k, k+1), so its centre
// is k + 0.5 (as MediaPipe's normalised coordinates times the image size). Output pixel (i, j)
// takes the rectangle point u = (i + 0.5) / size, v = (j + 0.5) / size.

#include <span>

#include "pipeline/hand/image_view.hpp"
#include "pipeline/hand/rotated_rect.hpp"

namespace ace::hand {

enum class Border { kZero, kReplicate };

// False (and `out` untouched) when the image is invalid or out.size() != size * size * 3.
bool warp_to_tensor(const RgbImageView& image, const RotatedRect& rect, int size, Border border,
                    std::span<float> out);

// The rectangle that letterboxes the whole image into a square input: centred, as large as the
// image's long side, unrotated.
RotatedRect whole_image_square(int width, int height);

}  // namespace ace::hand
