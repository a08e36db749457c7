#pragma once
// Reading pixels back from OpenGL: the one place where GL's bottom-up rows become the Image's
// top-down rows.
#include "image/image.hpp"
#include "image/raster.hpp"
#include "render/gl.hpp"

namespace articula::render {

// Reads a width x height RGBA8 rectangle from the origin of the framebuffer bound to
// GL_READ_FRAMEBUFFER (colour attachment 0) and returns it with rows top-down: GL's last row
// (the top of the picture) becomes the Image's row 0. Needs a current context.
image::Image readPixelsTopDown(int width, int height);

// The same into an existing image of out.width x out.height (its storage is reused).
void readPixelsTopDown(image::Image& out);

// Reads out.width x out.height pixels of the colour attachment `attachment` of the framebuffer
// bound to GL_READ_FRAMEBUFFER as (format, type), out.channels samples per pixel, into out's
// storage, rows top-down. The format and type must give exactly that many samples of T.
void readPixelsTopDown(GLenum attachment, GLenum format, GLenum type, image::Raster<float>& out);
void readPixelsTopDown(GLenum attachment, GLenum format, GLenum type, image::Image16& out);

// Turns premultiplied alpha (what blending over a transparent clear and the composite leave) into
// straight alpha, rounding to nearest; fully transparent and fully opaque pixels stay as they are.
void unpremultiplyAlpha(image::Image& image);

}  // namespace articula::render
