// SPDX-License-Identifier: MIT
// drug_crossing.csv: the drug particles (fluid particles that started in the needle) below a depth
// plane (solute.depth_plane, e.g. the dermis-fat interface) at every probe: their count and
// fraction, the concentration below the plane that the count means when the needle's dose is
// shared equally by the drug particles (count / N * dose / V_below; 2D: per metre of depth), and the
// solute amount below the plane from the diffusing concentration itself (sum V_i C_i). The first
// time the concentration reaches solute.effective_concentration is kept for the summary. Across
// ranks the counts are every rank's, rank 0 writes.
#pragma once
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

#include "app/errors.hpp"
#include "app/output/csv_resume.hpp"
#include "app/output/rank_sums.hpp"
#include "app/scene.hpp"

namespace hemosph::app {

template <int D>
class DrugCrossingProbe {
 public:
  DrugCrossingProbe(const std::string& directory, const Scene<D>& s, std::optional<double> resume = std::nullopt)
      : path_((std::filesystem::path(directory) / "drug_crossing.csv").string()),
        writes_(RankSums<D>(*s.solver).writes()) {
    const auto& st = *s.solute;
    plane_ = *st.depth_plane;
    const auto& dom = s.solver->domain();
    volume_below_ = plane_ - dom.lo[D - 1];
    for (int a = 0; a < D - 1; ++a) volume_below_ *= dom.hi[a] - dom.lo[a];
    if (!writes_) return;
    if (resume) {
      reopen_csv_after(out_, path_, *resume);
    } else {
      out_.open(path_);
      out_ << fmt::format("# drug particles below the plane {} = {:.6g} m ({} drug particles at the start){}\n",
                          D == 2 ? "y" : "z", plane_, st.drug_count, D == 2 ? "; 2D: amounts per metre of depth" : "");
      out_ << "time_s,drug_particles_below,fraction_below" << (st.dose ? ",concentration_below_mol_m3" : "")
           << ",solute_below_mol\n";
    }
    if (!out_) throw OutputError("cannot write " + path_);
  }

  void write(const Scene<D>& s) {
    const auto& st = *s.solute;
    const auto& p = s.solver->particles();
    std::size_t below = 0;
    double amount = 0.0;
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (!p.is_fluid(i) || p.position[i][D - 1] >= plane_) continue;
      amount += p.mass[i] / p.density[i] * p.solute[i];
      if (p.id[i] < st.drug.size() && st.drug[p.id[i]]) ++below;
    }
    double totals[2] = {static_cast<double>(below), amount};  // every rank's particles
    RankSums<D>(*s.solver).sum(totals, 2);
    below = static_cast<std::size_t>(std::llround(totals[0])), amount = totals[1];
    const double t = s.solver->time();
    const double fraction = static_cast<double>(below) / static_cast<double>(std::max<std::size_t>(1, st.drug_count));
    last_fraction_ = fraction;
    last_below_ = below;
    const double c = st.dose ? fraction * *st.dose / volume_below_ : 0.0;
    if (st.dose && st.effective && !reached_ && c >= *st.effective) reached_ = t;
    if (!writes_) return;
    out_ << fmt::format("{:.9g},{},{:.6g}", t, below, fraction);
    if (st.dose) out_ << fmt::format(",{:.6g}", c);
    out_ << fmt::format(",{:.6g}\n", amount);
    out_.flush();
    if (!out_) throw OutputError("cannot write " + path_);
  }

  std::optional<double> effective_reached() const { return reached_; }
  double last_fraction() const { return last_fraction_; }
  std::size_t last_below() const { return last_below_; }

 private:
  std::string path_;
  std::ofstream out_;
  bool writes_ = true;
  double plane_ = 0.0, volume_below_ = 0.0, last_fraction_ = 0.0;
  std::size_t last_below_ = 0;
  std::optional<double> reached_;
};

}  // namespace hemosph::app
