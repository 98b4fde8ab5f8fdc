// Encoding Cairo image surfaces: PNG tuned for speed (pages), JPEG for the HTML's panels and
// for the panel pixels that PDF and SVG embed (Cairo passes JPEG data through as it is).
#pragma once

#include <cairo.h>

#include <string>

namespace gamecomic::publish {

// An RGB24 surface as an 8-bit RGB PNG at zlib level 2: pages encode several times faster
// than at the default level, for a few percent more bytes.
std::string encodePng(cairo_surface_t* surface);

// An RGB24 surface as a baseline JPEG; gray when asked (one channel).
std::string encodeJpeg(cairo_surface_t* surface, int quality, bool gray);

// Attaches JPEG data to the surface so that PDF and SVG surfaces embed it instead of
// compressing the pixels again.
void attachJpeg(cairo_surface_t* surface, int quality, bool gray);

}  // namespace gamecomic::publish
