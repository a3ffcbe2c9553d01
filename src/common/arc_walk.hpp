// The order in which the kernels' arc reduction (best_dark_arc in src/x86/segment_test_blocks.inl,
// src/xsimd/classify_xsimd.hpp and src/hwy/classify_hwy.cpp) visits the ring: compile-time
// data only (every use is a constexpr variable), so it generates no code that ISA flags
// could change (docs/STYLE.md, pitfall 1).
//
// Each ring value has two uses: its pair max(x[2j], x[2j+1]) and one run's ends (x[2i-1]
// with x[2i+L], L the even run length). The walk follows those uses: from an even index k
// it forms the pair k, k+1, then joins the odd k+1 = 2i-1 with x[2i+L], the even index
// k+2+L where the next step starts. So each value is made just before its first use and is
// dead after its second; when the walk returns to where its cycle began (N/2 and (L+2)/2
// not coprime), a new cycle starts at the smallest even index not reached.
#ifndef FASTCORNER_SRC_COMMON_ARC_WALK_HPP
#define FASTCORNER_SRC_COMMON_ARC_WALK_HPP

namespace fastcorner {
namespace detail {

template <int N, int L>
struct ArcWalk {
  int even[N / 2];     // step s starts at the even ring index even[s]
  bool opens[N / 2];   // ... which the walk has not reached before: it is loaded there
  bool closes[N / 2];  // step s's ends close its cycle (the value after it is the cycle's first)
  constexpr ArcWalk() : even{}, opens{}, closes{} {
    bool seen[N / 2] = {};
    int k = 0, first = 0;
    for (int s = 0; s < N / 2; ++s) {
      if (seen[k / 2]) {
        k = 0;
        while (seen[k / 2]) k += 2;
      }
      opens[s] = s == 0 || k != (even[s - 1] + 2 + L) % N;
      if (opens[s]) first = k;
      even[s] = k;
      seen[k / 2] = true;
      k = (k + 2 + L) % N;
      closes[s] = k == first;
    }
  }
};

}  // namespace detail
}  // namespace fastcorner

#endif
