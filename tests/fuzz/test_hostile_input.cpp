// SPDX-License-Identifier: MIT
// Hostile input, replayed in the test suite: every case file of the project (valid and broken) is
// mutated a few thousand times (bytes flipped, spans deleted or repeated, YAML tokens and hostile
// numbers inserted, two files spliced) with a fixed seed, and each mutant must load to a scene or
// end in a CaseError: no crash, no other exception. The same targets run under libFuzzer with
// AddressSanitizer and UBSan in scripts/fuzz.sh (for hours, where wanted).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>

#include "tests/fuzz/case_loader_fuzz.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<std::string> seeds() {
  std::vector<std::string> out;
  for (const char* dir : {"cases/validation", "cases/vessels", "cases/examples", "tests/cases_broken"})
    for (const auto& e : fs::directory_iterator(fs::path(HEMOSPH_SOURCE_DIR) / dir))
      if (e.path().extension() == ".yaml") {
        std::ifstream in(e.path());
        std::stringstream ss;
        ss << in.rdbuf();
        out.push_back(ss.str());
      }
  std::sort(out.begin(), out.end());
  return out;
}

const std::string kNul(1, '\0');  // a NUL byte (the literal "\x00" would be an empty string)
const std::vector<std::string> kTokens = {
    ":",     "[",     "]",    "{",         "}",      "- ",     "\n",      "\n  ",    "  ",
    "#",     "&a ",   "*a",   "!!binary ", "<<: ",   "'",      "\"",      ",",       "~",
    "nan",   "inf",   "-inf", "1e308",     "-1e308", "1e-320", "0",       "-1",      "99999999999999999999",
    "0x1F",  "true",  "null", " um",       " mm/s",  " m^2/s", " kg/m^3", " deg",    " %",
    " mmHg", " Pa*s", " 1/0", "e",         "..",     "\t",     kNul,      "\xff\xfe"};

std::string mutate(const std::vector<std::string>& pool, std::mt19937_64& rng) {
  std::string s = pool[rng() % pool.size()];
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int k = 0; k < edits; ++k) {
    const std::size_t n = s.size();
    const std::size_t at = n ? rng() % n : 0;
    switch (rng() % 6) {
      case 0:  // flip a byte
        if (n) s[at] = static_cast<char>(rng() % 256);
        break;
      case 1:  // delete a span
        s.erase(at, 1 + rng() % 16);
        break;
      case 2:  // repeat a span
        s.insert(at, s.substr(at, 1 + rng() % 32));
        break;
      case 3:  // insert a token
      case 4: s.insert(at, kTokens[rng() % kTokens.size()]); break;
      case 5: {  // splice the tail of another file
        const std::string& o = pool[rng() % pool.size()];
        if (!o.empty()) s = s.substr(0, at) + o.substr(rng() % o.size());
        break;
      }
    }
  }
  return s;
}

}  // namespace

TEST(HostileInput, MutatedCaseFilesGiveCaseErrorsOnly) {
  const auto pool = seeds();
  ASSERT_GT(pool.size(), 50u);
  std::mt19937_64 rng(20261214);
  const int n = 20000;
  int built = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < n; ++k) {
    const std::string text = mutate(pool, rng);
    std::string unexpected;
    // Relative paths in a mutant (waveforms, references) resolve against cases/validation.
    bool scene = false;
    const bool ok =
        hemosph::fuzz::load_case_text(text, HEMOSPH_SOURCE_DIR "/cases/validation/mutant.yaml", unexpected, &scene);
    ASSERT_TRUE(ok) << "mutant " << k << " escaped with: " << unexpected << "\n---\n" << text;
    built += scene;
  }
  std::printf("  %d mutants in %.1f s: %d built a scene, the rest gave a CaseError\n", n,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), built);
  EXPECT_GT(built, n / 50) << "the mutations should leave some cases valid (else the loader's deep paths go untested)";
}

TEST(HostileInput, MutatedWaveformsGiveCaseErrorsOnly) {
  const fs::path dir = fs::temp_directory_path() / "hemosph_test_fuzz";
  fs::create_directories(dir);
  const std::vector<std::string> pool = {"time_s,force_m_s2\n0,1.0\n0.2,2.0\n0.4,1.5\n0.6,0.5\n",
                                         "# waveform\n0 s, 1 m/s^2\n100 ms, 3 m/s^2\n0.7 s, -1 m/s^2\n"};
  std::mt19937_64 rng(7);
  for (int k = 0; k < 1000; ++k) {
    const std::string bytes = mutate(pool, rng);
    std::string unexpected;
    ASSERT_TRUE(hemosph::fuzz::load_waveform_bytes(bytes, dir, unexpected))
        << "waveform mutant " << k << " escaped with: " << unexpected << "\n---\n"
        << bytes;
  }
}
