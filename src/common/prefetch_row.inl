// The image row stage 1 prefetches while it tests row y: kPrefetchRows below the window's
// newest row (y + radius), or the image's last. A frame that comes from memory rather than
// the caches (a camera's, a file's) had stage 1 wait for each new row: the hardware's
// prefetchers stop at every 4 KB page, two rows of a 1920-pixel frame, and such frames took
// 1.3 to 1.6 times as long as with the prefetch, once per block (docs/kernels-x86.md).
//
// Textually included INSIDE each kernel's own namespace (by src/x86/segment_test_blocks.inl
// and src/common/block_lists.inl), so every copy is compiled with that kernel's flags and
// has internal linkage (docs/STYLE.md, pitfall 1). No include guard: Highway compiles its
// file once per target.
enum { kPrefetchRows = 2 };

inline const std::uint8_t* prefetch_row(const detail::BandJob& job, int y) {
  const int ahead = y + job.radius + kPrefetchRows;
  return job.image + static_cast<std::ptrdiff_t>(ahead < job.height ? ahead : job.height - 1) * job.stride;
}
