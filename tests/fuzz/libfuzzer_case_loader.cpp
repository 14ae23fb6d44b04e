// SPDX-License-Identifier: MIT
// libFuzzer entry (clang -fsanitize=fuzzer,address,undefined; built by scripts/fuzz.sh): the first
// byte picks the target (even: a case file, odd: a waveform CSV), the rest is the input. Anything
// but a CaseError aborts, which libFuzzer records as a crash with its input.
#include <cstdio>
#include <cstdlib>

#include "tests/fuzz/case_loader_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string body(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::string unexpected;
  const bool ok = data[0] % 2 == 0
                      ? hemosph::fuzz::load_case_text(body, "fuzz.yaml", unexpected)
                      : hemosph::fuzz::load_waveform_bytes(body, std::filesystem::temp_directory_path(), unexpected);
  if (!ok) {
    std::fprintf(stderr, "unexpected exception: %s\n", unexpected.c_str());
    std::abort();
  }
  return 0;
}
