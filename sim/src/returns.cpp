// Beam footprint sampling and the return selection of a multi-return lidar.
#include "spanbench/sim/returns.hpp"

#include <algorithm>
#include <cmath>

namespace spanbench::sim {

std::vector<SubRay> BeamFootprint(const LidarConfig& config) {
    const int n = config.beam_mode == BeamMode::kSingle ? 1 : config.subrays;
    if (n == 1) return {SubRay{}};
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    const double half_h = 0.5e-3 * config.divergence_h_mrad;
    const double half_v = 0.5e-3 * config.divergence_v_mrad;
    std::vector<SubRay> rays(n);
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        // Equal-area samples of the unit disc; ρ = 1 is the 1/e² radius of a Gaussian beam.
        const double rho = std::sqrt((i + 0.5) / n);
        const double phi = i * golden;
        rays[i].h_rad = rho * std::cos(phi) * half_h;
        rays[i].v_rad = rho * std::sin(phi) * half_v;
        rays[i].weight = std::exp(-2.0 * rho * rho);
        rays[i].inv_norm =
            1.0 / std::sqrt(1.0 + rays[i].h_rad * rays[i].h_rad + rays[i].v_rad * rays[i].v_rad);
        sum += rays[i].weight;
    }
    for (SubRay& r : rays) r.weight /= sum;
    return rays;
}

int FormReturns(std::vector<SubHit>& hits, const LidarConfig& config, Return out[2]) {
    if (hits.empty()) return 0;
    std::sort(hits.begin(), hits.end(),
              [](const SubHit& a, const SubHit& b) { return a.range_m < b.range_m; });
    // Merge consecutive hits into echoes; the echo's label is its strongest contributor's.
    Return echoes[16];
    int n_echoes = 0;
    double best_part = -1.0;
    double weighted_range = 0.0;
    const double ref2 = config.energy_reference_range_m * config.energy_reference_range_m;
    for (std::size_t i = 0; i < hits.size(); ++i) {
        const SubHit& h = hits[i];
        const bool starts = i == 0 || h.range_m - hits[i - 1].range_m > config.return_separation_m;
        if (starts) {
            if (n_echoes > 0)
                echoes[n_echoes - 1].range_m = weighted_range / echoes[n_echoes - 1].energy;
            if (n_echoes == 16) break;
            echoes[n_echoes++] = Return{};
            best_part = -1.0;
            weighted_range = 0.0;
        }
        Return& e = echoes[n_echoes - 1];
        const double reflected = h.weight * h.albedo * h.cos_incidence;
        const double energy = reflected * ref2 / std::max(h.range_m * h.range_m, 1e-6);
        e.energy += energy;
        e.reflectivity += reflected;
        weighted_range += energy * h.range_m;
        if (energy > best_part) {
            best_part = energy;
            e.label = h.label;
        }
    }
    echoes[n_echoes - 1].range_m = weighted_range / std::max(echoes[n_echoes - 1].energy, 1e-300);

    int strongest = -1, second = -1, last = -1;
    for (int i = 0; i < n_echoes; ++i) {
        if (echoes[i].energy < config.min_return_energy || !(echoes[i].energy > 0.0)) continue;
        last = i;
        if (strongest < 0 || echoes[i].energy > echoes[strongest].energy) {
            second = strongest;
            strongest = i;
        } else if (second < 0 || echoes[i].energy > echoes[second].energy) {
            second = i;
        }
    }
    if (strongest < 0) return 0;
    switch (config.return_mode) {
        case ReturnMode::kStrongest:
            out[0] = echoes[strongest];
            return 1;
        case ReturnMode::kLast:
            out[0] = echoes[last];
            return 1;
        case ReturnMode::kDual: {
            out[0] = echoes[strongest];
            const int other = last != strongest ? last : second;
            if (other < 0) return 1;
            out[1] = echoes[other];
            return 2;
        }
    }
    return 0;
}

}  // namespace spanbench::sim
