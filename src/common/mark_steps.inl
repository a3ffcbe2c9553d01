// The marks of the steps of a strength row that hold a strength, for the NMS
// (BandJob::nonzero_steps in src/core/kernel.hpp), as the kernels that make them write them.
//
// Textually included INSIDE each kernel's own namespace (by src/x86/segment_test_blocks.inl
// and src/common/block_lists.inl), so every copy is compiled with that kernel's flags and
// has internal linkage (docs/STYLE.md, pitfall 1). No include guard: Highway compiles its
// file once per target.

// The 64-pixel steps of a row that the non-zero strengths `lanes` (bit i for x + i, at most
// 64 lanes) fall in, at most two, marked with add(); the caller flush()es. The bits are
// gathered in a register while the blocks stay in one word of marks and ORed into it when
// they leave it or at flush(): a read-modify-write per block would chain the blocks through
// memory, which took from avx512-vbmi2's expansion loop what its NMS gained.
struct MarkWriter {
  std::uint64_t* word = nullptr;
  std::uint64_t bits = 0;
  __attribute__((always_inline)) void add(std::uint64_t* marks, int x, std::uint64_t lanes) {
    const int step = x >> 6, b = step & 63;
    std::uint64_t* at = marks + (step >> 6);
    if (at != word) {
      flush();
      word = at;
    }
    const bool first = (lanes << (x & 63)) != 0;
    const bool spill = (lanes >> 1 >> (63 - (x & 63))) != 0;  // lanes in the next step
    bits |= std::uint64_t{first} << b | std::uint64_t{spill && b != 63} << ((b + 1) & 63);
    if (spill && b == 63) at[1] |= 1;  // the next step starts the next word
  }
  __attribute__((always_inline)) void flush() {
    if (word != nullptr) *word |= bits;
    bits = 0;
  }
};

// Row y's marks, or nullptr when the job asks for none.
inline std::uint64_t* row_marks(const detail::BandJob& job, int y) {
  return job.nonzero_steps != nullptr ? job.nonzero_steps + (y - job.y_begin) * job.steps_stride
                                      : nullptr;
}
