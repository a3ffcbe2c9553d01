// Status names, the kernel list and the dispatcher's choice, as the public API shows them.
#include "../../dispatch/registry.hpp"
#include "fastcorner/fastcorner.hpp"

#ifndef FASTCORNER_VERSION_STRING
#define FASTCORNER_VERSION_STRING "0.0.0"
#endif

namespace fastcorner {

const char* status_name(Status status) noexcept {
  switch (status) {
    case Status::ok: return "ok";
    case Status::truncated: return "output truncated to capacity";
    case Status::null_data: return "null image data";
    case Status::negative_size: return "negative image size";
    case Status::stride_too_small: return "stride smaller than width";
    case Status::size_overflow: return "image size overflows";
    case Status::unknown_pattern: return "unknown pattern";
    case Status::threshold_out_of_range: return "threshold out of range";
    case Status::invalid_options: return "invalid options";
    case Status::unknown_kernel: return "unknown kernel";
    case Status::kernel_unavailable: return "kernel unavailable";
    case Status::out_of_memory: return "out of memory";
    case Status::invalid_argument: return "invalid argument";
  }
  return "unknown status";
}

std::size_t kernel_count() noexcept { return detail::registry_size(); }

KernelInfo kernel_info(std::size_t index) noexcept {
  if (index >= detail::registry_size()) return KernelInfo{"", "", false, false, false};
  const detail::KernelEntry& k = detail::registry_entry(index);
  // supported is the CPU's answer alone, so that a build that leaves a kernel out still
  // says whether this CPU could run it
  return KernelInfo{k.name, k.description, k.classify != nullptr, detail::supported_here(k),
                    detail::auto_choice().kernel == &k};
}

DispatchInfo dispatch_info() noexcept {
  const detail::AutoChoice& c = detail::auto_choice();
  return DispatchInfo{c.kernel->name, c.requested, c.fallback_reason, c.basis};
}

const char* version() noexcept { return FASTCORNER_VERSION_STRING; }

}  // namespace fastcorner
