// The kernel registry: every kernel this library knows, in priority order, and the
// dispatcher's choice.
#ifndef FASTCORNER_DISPATCH_REGISTRY_HPP
#define FASTCORNER_DISPATCH_REGISTRY_HPP

#include <cstddef>

#include "kernels.hpp"

namespace fastcorner {
namespace detail {

struct KernelEntry {
  const char* name;
  const char* description;
  ClassifyBandFn classify;  // nullptr when not compiled in
  bool (*supported)();      // can this CPU run it
  bool auto_eligible;       // may "auto" pick it (the reference oracle may not)
  // The default NMS rule and marks for this kernel's frames when it has them at its own
  // width (the 512-bit and the 128-bit kernels); nullptrs: the CPU's choice (strict_nms in
  // dispatch/kernels.hpp, AVX2 where the CPU has it).
  StrictNms suppress{nullptr, nullptr};
  // Does the kernel mark the steps of its strength rows (BandJob::nonzero_steps)? If not,
  // the detector marks them with suppress.mark before the NMS.
  bool marks_steps = false;
};

std::size_t registry_size() noexcept;
const KernelEntry& registry_entry(std::size_t index) noexcept;
// nullptr when no kernel has this name.
const KernelEntry* find_kernel(const char* name) noexcept;
inline bool usable(const KernelEntry& k) { return k.classify != nullptr && k.supported(); }

// The kernel "auto" means, chosen once (thread-safe): the first usable auto-eligible
// entry (on AMD CPUs avx512 first), or the one FASTCORNER_KERNEL names if it is usable.
struct AutoChoice {
  const KernelEntry* kernel;
  const char* requested;        // FASTCORNER_KERNEL or ""
  const char* fallback_reason;  // "" when honoured or not requested
  const char* basis;            // which rule chose `kernel` (never empty)
};
const AutoChoice& auto_choice() noexcept;

}  // namespace detail
}  // namespace fastcorner

#endif
