#include "canvas/font.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "common/error.hpp"

namespace articula::canvas {
namespace {

// FreeType is built without FT_CONFIG_OPTION_ERROR_STRINGS on Debian, so FT_Error_String returns
// null; fterrors.h documents this way of building the table ourselves.
const char* errorText(FT_Error code) {
#undef FTERRORS_H_
#define FT_ERRORDEF(e, v, s) \
  case v:                    \
    return s;
#define FT_ERROR_START_LIST switch (code) {
#define FT_ERROR_END_LIST }
#include FT_ERRORS_H
  return "unknown FreeType error";
}

// Decodes UTF-8; malformed or truncated sequences, overlong forms and surrogates become U+FFFD.
std::vector<char32_t> decodeUtf8(std::string_view s) {
  std::vector<char32_t> out;
  out.reserve(s.size());
  std::size_t i = 0;
  while (i < s.size()) {
    const auto b0 = static_cast<unsigned char>(s[i]);
    int extra = 0;
    char32_t cp = 0;
    char32_t min = 0;
    if (b0 < 0x80) {
      cp = b0;
    } else if ((b0 & 0xE0) == 0xC0) {
      extra = 1, cp = b0 & 0x1Fu, min = 0x80;
    } else if ((b0 & 0xF0) == 0xE0) {
      extra = 2, cp = b0 & 0x0Fu, min = 0x800;
    } else if ((b0 & 0xF8) == 0xF0) {
      extra = 3, cp = b0 & 0x07u, min = 0x10000;
    } else {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    bool ok = true;
    for (int k = 0; k < extra; ++k, ++j) {
      if (j >= s.size() || (static_cast<unsigned char>(s[j]) & 0xC0) != 0x80) {
        ok = false;
        break;
      }
      cp = (cp << 6) | (static_cast<unsigned char>(s[j]) & 0x3Fu);
    }
    if (!ok || cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
      out.push_back(U'\uFFFD');
      i = ok ? j : std::max(j, i + 1);
      continue;
    }
    out.push_back(cp);
    i = j;
  }
  return out;
}

// A rendered glyph: its coverage bitmap and where it sits relative to the pen on the baseline.
struct Glyph {
  int left = 0;  // bitmap's left edge, right of the pen
  int top = 0;   // bitmap's top edge, above the baseline
  int width = 0, rows = 0;
  FT_Pos advance = 0;                  // 26.6 pixels
  std::vector<std::uint8_t> coverage;  // rows * width, top-down
};

struct SizeCache {
  TextMetrics metrics;  // width unused
  std::unordered_map<FT_UInt, Glyph> glyphs;
};

// One glyph placed along a line: pen position in whole pixels from the text's start.
struct Placed {
  const Glyph* glyph;
  int x;
};

struct Layout {
  std::vector<Placed> glyphs;
  TextMetrics metrics;
  // The union of the glyph bitmaps relative to the pen's start, [x0, x1) x [y0, y1), y down.
  int inkX0 = 0, inkY0 = 0, inkX1 = 0, inkY1 = 0;
};

int roundDiv64(FT_Pos v) {
  return static_cast<int>(std::lround(static_cast<double>(v) / 64.0));
}

}  // namespace

struct Font::Impl {
  std::string path;
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  bool kerning = false;
  int currentSize = 0;
  std::unordered_map<int, SizeCache> sizes;

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    if (face != nullptr) FT_Done_Face(face);
    if (library != nullptr) FT_Done_FreeType(library);
  }

  void select(int px) {
    if (px == currentSize) return;
    const auto size = static_cast<FT_UInt>(px);
    if (FT_Set_Pixel_Sizes(face, size, size) != 0) {
      // Only fixed-size bitmap fonts refuse; keep the size they have.
      return;
    }
    currentSize = px;
  }

  SizeCache& cacheFor(int px) {
    auto [it, inserted] = sizes.try_emplace(px);
    if (inserted) {
      select(px);
      TextMetrics& m = it->second.metrics;
      m.ascent =
          static_cast<int>(std::ceil(static_cast<double>(face->size->metrics.ascender) / 64.0));
      m.descent =
          static_cast<int>(std::ceil(-static_cast<double>(face->size->metrics.descender) / 64.0));
      m.capHeight = static_cast<int>(std::lround(0.72 * px));
      const FT_UInt h = FT_Get_Char_Index(face, 'H');
      if (h != 0 && FT_Load_Glyph(face, h, FT_LOAD_DEFAULT | FT_LOAD_TARGET_LIGHT) == 0) {
        m.capHeight = roundDiv64(face->glyph->metrics.horiBearingY);
      }
    }
    return it->second;
  }

  const Glyph& glyph(SizeCache& cache, int px, FT_UInt index) {
    auto [it, inserted] = cache.glyphs.try_emplace(index);
    if (!inserted) return it->second;
    select(px);
    Glyph& g = it->second;
    if (FT_Load_Glyph(face, index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) != 0) return g;
    const FT_GlyphSlot slot = face->glyph;
    const FT_Bitmap& bm = slot->bitmap;
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.advance = slot->advance.x;
    g.width = static_cast<int>(bm.width);
    g.rows = static_cast<int>(bm.rows);
    g.coverage.assign(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.rows), 0);
    const int pitch = std::abs(bm.pitch);
    for (int y = 0; y < g.rows; ++y) {
      // A negative pitch means the buffer starts with the bottom row.
      const int srcRow = bm.pitch >= 0 ? y : g.rows - 1 - y;
      const unsigned char* src = bm.buffer + static_cast<std::ptrdiff_t>(srcRow) * pitch;
      std::uint8_t* dst =
          g.coverage.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width);
      for (int x = 0; x < g.width; ++x) {
        if (bm.pixel_mode == FT_PIXEL_MODE_MONO) {
          dst[x] = (src[x / 8] & (0x80 >> (x % 8))) != 0 ? 255 : 0;
        } else if (bm.pixel_mode == FT_PIXEL_MODE_GRAY) {
          const int levels = std::max(2, int{bm.num_grays});
          dst[x] = static_cast<std::uint8_t>(src[x] * 255 / (levels - 1));
        }
      }
    }
    return g;
  }

  Layout layout(std::string_view utf8, int pixelSize) {
    const int px = std::clamp(pixelSize, 1, 2000);
    SizeCache& cache = cacheFor(px);
    Layout out;
    out.metrics = cache.metrics;
    FT_Pos pen = 0;
    FT_UInt previous = 0;
    bool anyInk = false;
    for (const char32_t cp : decodeUtf8(utf8)) {
      const FT_UInt index = FT_Get_Char_Index(face, cp);
      if (kerning && previous != 0 && index != 0) {
        select(px);
        FT_Vector delta{0, 0};
        if (FT_Get_Kerning(face, previous, index, FT_KERNING_DEFAULT, &delta) == 0) pen += delta.x;
      }
      const Glyph& g = glyph(cache, px, index);
      const int x = roundDiv64(pen);
      out.glyphs.push_back({&g, x});
      if (g.width > 0 && g.rows > 0) {
        const int x0 = x + g.left, y0 = -g.top;
        if (!anyInk) {
          out.inkX0 = x0, out.inkY0 = y0, out.inkX1 = x0 + g.width, out.inkY1 = y0 + g.rows;
          anyInk = true;
        } else {
          out.inkX0 = std::min(out.inkX0, x0);
          out.inkY0 = std::min(out.inkY0, y0);
          out.inkX1 = std::max(out.inkX1, x0 + g.width);
          out.inkY1 = std::max(out.inkY1, y0 + g.rows);
        }
      }
      pen += g.advance;
      previous = index;
    }
    out.metrics.width = roundDiv64(pen);
    return out;
  }
};

std::string defaultFontPath() {
  return ARTICULA_FONT;
}

Font::Font(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  auto fail = [&](FT_Error e) {
    return EnvironmentError("font: cannot load '" + path + "': " + errorText(e));
  };
  if (const FT_Error e = FT_Init_FreeType(&impl_->library); e != 0) throw fail(e);
  if (const FT_Error e = FT_New_Face(impl_->library, path.c_str(), 0, &impl_->face); e != 0) {
    impl_->face = nullptr;
    throw fail(e);
  }
  if (impl_->face->charmap == nullptr) {
    throw EnvironmentError("font: cannot load '" + path + "': no Unicode character map");
  }
  impl_->kerning = FT_HAS_KERNING(impl_->face);
}

Font::~Font() = default;
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;

const std::string& Font::path() const {
  return impl_->path;
}

TextMetrics Font::measure(std::string_view utf8, int pixelSize) {
  return impl_->layout(utf8, pixelSize).metrics;
}

Rect Font::draw(image::Image& im, std::string_view utf8, Point anchor, const TextStyle& style,
                const Clip& clip) {
  const Layout lay = impl_->layout(utf8, style.pixelSize);
  const TextMetrics& m = lay.metrics;

  // The pen's start relative to the anchor, in the text's frame (x along the writing, y down).
  int ox = 0, oy = 0;
  if (style.align == Align::centre) ox = -m.width / 2;
  if (style.align == Align::right) ox = -m.width;
  if (style.baseline == Baseline::top) oy = m.ascent;
  if (style.baseline == Baseline::bottom) oy = -m.descent;
  if (style.baseline == Baseline::middle) oy = (m.capHeight + 1) / 2;

  const int ax = static_cast<int>(std::floor(anchor.x + 0.5));
  const int ay = static_cast<int>(std::floor(anchor.y + 0.5));
  const bool up = style.direction == Direction::up;
  // Text-frame offset (a, b) from the anchor goes to (a, b) on the image, or to (b, -a) when the
  // text reads upwards; a text-frame pixel cell (u, v) then lands on pixel (v, -u - 1).
  const int px0 = up ? ax + oy : ax + ox;  // image position of the pen's start
  const int py0 = up ? ay - ox : ay + oy;

  // Glyphs are composed into one coverage buffer first, so that overlapping neighbours (kerned
  // pairs, accents) are not blended twice.
  const int w = lay.inkX1 - lay.inkX0, h = lay.inkY1 - lay.inkY0;
  if (w > 0 && h > 0) {
    std::vector<std::uint8_t> buffer(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
    for (const Placed& p : lay.glyphs) {
      const Glyph& g = *p.glyph;
      for (int y = 0; y < g.rows; ++y) {
        const int by = -g.top + y - lay.inkY0;
        for (int x = 0; x < g.width; ++x) {
          const int bx = p.x + g.left + x - lay.inkX0;
          std::uint8_t& dst = buffer[static_cast<std::size_t>(by) * static_cast<std::size_t>(w) +
                                     static_cast<std::size_t>(bx)];
          dst = std::max(
              dst, g.coverage[static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width) +
                              static_cast<std::size_t>(x)]);
        }
      }
    }
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const std::uint8_t c = buffer[static_cast<std::size_t>(v) * static_cast<std::size_t>(w) +
                                      static_cast<std::size_t>(u)];
        if (c == 0) continue;
        const int tu = u + lay.inkX0, tv = v + lay.inkY0;  // relative to the pen's start
        const int x = up ? px0 + tv : px0 + tu;
        const int y = up ? py0 - tu - 1 : py0 + tv;
        if (x < clip.x0 || y < clip.y0 || x >= clip.x1 || y >= clip.y1) continue;
        blendPixel(im, x, y, style.color, c / 255.0);
      }
    }
  }

  auto box = [](int x0, int y0, int x1, int y1) {
    return Rect{static_cast<double>(x0), static_cast<double>(y0), static_cast<double>(x1),
                static_cast<double>(y1)};
  };
  if (up) return box(px0 - m.ascent, py0 - m.width, px0 + m.descent, py0);
  return box(px0, py0 - m.ascent, px0 + m.width, py0 + m.descent);
}

std::string fitText(Font& font, std::string_view text, int pixelSize, double maxWidth, Ellipsis where) {
  if (font.measure(text, pixelSize).width <= maxWidth) return std::string(text);
  // Where each character starts (a continuation byte 10xxxxxx never does), and the end.
  std::vector<std::size_t> starts;
  for (std::size_t i = 0; i < text.size(); ++i)
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) starts.push_back(i);
  const std::size_t count = starts.size();
  starts.push_back(text.size());
  for (std::size_t kept = count; kept-- > 0;) {
    const std::size_t tail = where == Ellipsis::middle ? (kept + 1) / 2 : 0;
    const std::size_t head = kept - tail;
    std::string candidate(text.substr(0, starts[head]));
    candidate += "\u2026";
    candidate += text.substr(starts[count - tail]);
    if (font.measure(candidate, pixelSize).width <= maxWidth) return candidate;
  }
  return "\u2026";
}

}  // namespace articula::canvas
