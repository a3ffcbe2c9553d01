// Input, option and kernel-name checks (docs/SPEC.md section 1), done once before any kernel
// runs.
#ifndef FASTCORNER_SRC_CORE_VALIDATE_HPP
#define FASTCORNER_SRC_CORE_VALIDATE_HPP

#include "fastcorner/fastcorner.hpp"

namespace fastcorner {
namespace detail {

struct Check {
  Status status;
  const char* message;  // static storage
};

Check validate_image(const ImageView& image) noexcept;
Check validate_options(const Options& options) noexcept;

struct KernelEntry;
struct CpuFeatures;
// Everything a detection call checks before it runs: the image, the options, and the kernel
// they name. Returns the kernel, or nullptr with `check` set.
const KernelEntry* validate_call(const ImageView& image, const Options& options,
                                 Check& check) noexcept;
// The kernel an Options::kernel name picks on a CPU with `features`: "auto" (or nullptr) is
// this process's choice (auto_choice), any other name that kernel if it is compiled in and
// the CPU runs it, else nullptr with `error` set. validate_call passes cpu_features().
const KernelEntry* resolve_kernel(const char* name, const CpuFeatures& features,
                                  Check& error) noexcept;

}  // namespace detail
}  // namespace fastcorner

#endif
