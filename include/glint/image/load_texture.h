// glint/image/load_texture.h -- image files into textures for the sampler (raster/sampler.h).
//
// A Texture is linear RGBA float with PREMULTIPLIED alpha, because the highlight pass blends
// premultiplied-over and a bilinear filter must run on premultiplied texels (filtering
// straight alpha bleeds the colour of transparent texels into the edge).
//  - Channels: 1 -> grey, opaque (a = 1); 2 -> grey + alpha; 3 -> RGB, opaque; 4 -> RGBA.
//    More channels: R, G, B (and A if present) by name; otherwise the file is rejected.
//  - Transfer: integer files (8 or 16 bit: PNG, JPEG, TIFF, ...) are sRGB-encoded unless
//    the file declares itself linear (a PNG's gAMA of 1.0 without sRGB chunk; OpenImageIO's
//    oiio:ColorSpace "Linear" for the formats it reads); they are
//    decoded to linear with the exact sRGB curve (srgb.h). Float files (EXR, HDR, float
//    TIFF) are taken as linear. Alpha is never decoded.
//  - Alpha: a file whose alpha is straight (PNG always, TIFF when it says so: OpenImageIO
//    reports oiio:UnassociatedAlpha) is premultiplied here, after linearisation; a file
//    whose alpha is already associated (EXR, by its convention) is taken as is.
//  - Row 0 of the texture is the top row of the file.
#pragma once

#include <filesystem>

#include "glint/raster/sampler.h"

namespace glint::image {

// Throws InputError(path, place, reason): file missing or unreadable, unusable channel set,
// or a non-finite value (place "texel (x, y) channel C").
raster::Texture load_texture(const std::filesystem::path& path);

}  // namespace glint::image
