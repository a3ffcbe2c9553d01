// The kernel's entry behind its classify_band: the pattern's classify_rows (from
// stage_lists.inl or compact_lanes.inl, included before this file), or the scratch for rows
// narrower than one block.
// Textually included by an ISA file INSIDE its own `namespace fastcorner::<isa> { namespace
// { ... } }`, last of the x86 files (docs/STYLE.md, pitfall 1).

// Rows narrower than one block go through a scratch one block wide, and so back through
// this kernel's entry (src/core/narrow_band.hpp): pixel by pixel, a 64x64 frame took
// `avx512` 0.17 ms.
void classify_band_impl(const detail::BandJob& job) {
  if (job.width - 2 * job.radius < O::kLanes) {
    detail::classify_narrow_band(job, O::kLanes, &classify_band);
    return;
  }
  switch (job.ring_size * 100 + job.arc) {
    case 1609: classify_rows<16, 9>(job); break;
    case 1610: classify_rows<16, 10>(job); break;
    case 1611: classify_rows<16, 11>(job); break;
    case 1612: classify_rows<16, 12>(job); break;
    case 1207: classify_rows<12, 7>(job); break;
    case 805: classify_rows<8, 5>(job); break;
    default: break;  // validated before: unreachable
  }
}
