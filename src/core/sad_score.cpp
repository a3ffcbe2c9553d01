#include "sad_score.hpp"

#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>  // baseline on x86-64: 16 pixels' sums at once
#endif

namespace fastcorner {
namespace detail {
namespace {

// S_bright and S_dark without a branch per ring pixel: with t the caller's threshold
// (t_strict + term_offset), a ring pixel v adds max(v - p - t, 0) to S_bright and
// max(p - v - t, 0) to S_dark. That is the SPEC's sum: a pixel of the brighter class
// (v > p + t_strict) adds v - p - t >= 0, any other adds 0 (v - p - t <= 0 there, as
// term_offset is 0 or 1), and the same for the darker class.
int sad_of(const std::uint8_t* at, const std::ptrdiff_t* offset, int ring, int t) {
  const int p = at[0];
  int bright = 0, dark = 0;
  for (int k = 0; k < ring; ++k) {
    const int v = at[offset[k]];
    const int b = v - p - t, d = p - v - t;
    bright += b > 0 ? b : 0;
    dark += d > 0 ? d : 0;
  }
  return bright > dark ? bright : dark;
}

// The score stored for one pixel: its SAD where it is a corner, else 0.
std::uint16_t sad_or_zero(const std::uint8_t* at, std::uint8_t strength, const std::ptrdiff_t* offset,
                          int ring, int t) {
  return static_cast<std::uint16_t>(strength != 0 ? sad_of(at, offset, ring, t) : 0);
}

#if defined(__SSE2__)
// The same for the 16 pixels [at, at + 16), in unsigned bytes: max(v - p - t, 0) is
// subs(v, p + t) and max(p - v - t, 0) is subs(p - t, v), with p + t and p - t saturated
// (where p + t passes 255 no pixel is brighter, and subs(v, 255) is 0; where p - t is below 0
// none is darker, and subs(0, v) is 0). The sums, at most 16 * 255, go in 16-bit lanes.
// Stores 16 scores at sad, 0 where strength is 0.
void sad_of_16(const std::uint8_t* at, const std::uint8_t* strength, const std::ptrdiff_t* offset,
               int ring, int t_strict, int term_offset, std::uint16_t* sad) {
  auto load = [](const std::uint8_t* p) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p)); };
  const __m128i zero = _mm_setzero_si128();
  const __m128i ts = _mm_set1_epi8(static_cast<char>(t_strict));
  const __m128i extra = _mm_set1_epi8(static_cast<char>(term_offset));
  const __m128i p = load(at);
  const __m128i above = _mm_adds_epu8(_mm_adds_epu8(p, ts), extra);  // p + t
  const __m128i below = _mm_subs_epu8(_mm_subs_epu8(p, ts), extra);  // p - t
  __m128i bright_lo = zero, bright_hi = zero, dark_lo = zero, dark_hi = zero;
  for (int k = 0; k < ring; ++k) {
    const __m128i v = load(at + offset[k]);
    const __m128i b = _mm_subs_epu8(v, above), d = _mm_subs_epu8(below, v);
    bright_lo = _mm_add_epi16(bright_lo, _mm_unpacklo_epi8(b, zero));
    bright_hi = _mm_add_epi16(bright_hi, _mm_unpackhi_epi8(b, zero));
    dark_lo = _mm_add_epi16(dark_lo, _mm_unpacklo_epi8(d, zero));
    dark_hi = _mm_add_epi16(dark_hi, _mm_unpackhi_epi8(d, zero));
  }
  const __m128i none = _mm_cmpeq_epi8(load(strength), zero);  // 0xff where not a corner
  const __m128i lo = _mm_andnot_si128(_mm_unpacklo_epi8(none, none), _mm_max_epi16(bright_lo, dark_lo));
  const __m128i hi = _mm_andnot_si128(_mm_unpackhi_epi8(none, none), _mm_max_epi16(bright_hi, dark_hi));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(sad), lo);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(sad + 8), hi);
}
#endif

}  // namespace

// Most of a row is not a corner, so its strengths are read 16 at a time and a stretch
// without one costs a test and a store of zeros (a branch per pixel and two per ring pixel
// made a frame with SAD scores 7 times as slow as one with threshold scores).
void sad_scores_row(const BandJob& job, int y, const std::uint8_t* strength, int term_offset,
                    std::uint16_t* sad) {
  const std::uint8_t* row = job.image + y * job.stride;
  const int x_end = job.width - job.radius;
  const int ring = job.ring_size, t = job.t_strict + term_offset;
  const std::ptrdiff_t* offset = job.ring_offset;
  int x = job.radius;
  for (; x + 16 <= x_end; x += 16) {
    std::uint64_t words[2];
    std::memcpy(words, strength + x, 16);
    if ((words[0] | words[1]) == 0) {
      std::memset(sad + x, 0, 16 * sizeof(std::uint16_t));
      continue;
    }
#if defined(__SSE2__)
    sad_of_16(row + x, strength + x, offset, ring, job.t_strict, term_offset, sad + x);
#else
    for (int i = x; i < x + 16; ++i) sad[i] = sad_or_zero(row + i, strength[i], offset, ring, t);
#endif
  }
  for (; x < x_end; ++x) sad[x] = sad_or_zero(row + x, strength[x], offset, ring, t);
}

}  // namespace detail
}  // namespace fastcorner
