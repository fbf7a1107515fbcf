// WireModel evaluation: the stored polynomial back in world coordinates (Sec. III-B).
#include <cmath>

#include "spanbench/localizer/prior_map.hpp"

namespace spanbench::localizer {

Eigen::Vector2d RotateToWirePlane(double yaw, const Eigen::Vector2d& xy) {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {c * xy.x() - s * xy.y(), s * xy.x() + c * xy.y()};  // Eq. (2), about z
}

Eigen::Vector2d RotateFromWirePlane(double yaw, const Eigen::Vector2d& xy_rot) {
    return RotateToWirePlane(-yaw, xy_rot);
}

double WireModel::yaw() const {
    const Eigen::Vector2f d = (end_b - end_a).head<2>();
    return std::atan2(static_cast<double>(d.x()), static_cast<double>(d.y()));  // Eq. (1)
}

double WireModel::Height(double y_rot) const {
    const double y0 = curve_a.x(), y1 = curve_b.x();
    const double u = (2.0 * y_rot - y0 - y1) / (y1 - y0);
    double z = 0.0;  // Horner on Eq. (3) with phi_k(u) = u^k
    for (auto it = coefficients.rbegin(); it != coefficients.rend(); ++it) z = z * u + *it;
    return z;
}

double WireModel::Lateral() const {
    const double psi = yaw();
    const Eigen::Vector2d a = RotateToWirePlane(psi, end_a.head<2>().cast<double>());
    const Eigen::Vector2d b = RotateToWirePlane(psi, end_b.head<2>().cast<double>());
    return 0.5 * (a.x() + b.x());
}

Eigen::Vector3d WireModel::PointAt(double y_rot) const {
    const Eigen::Vector2d xy = RotateFromWirePlane(yaw(), Eigen::Vector2d(Lateral(), y_rot));
    return {xy.x(), xy.y(), Height(y_rot)};
}

std::vector<Eigen::Vector3d> WireModel::Sample(double spacing_m) const {
    std::vector<Eigen::Vector3d> out;
    const double y0 = curve_a.x(), y1 = curve_b.x();
    if (!(spacing_m > 0.0) || !(y1 > y0)) return out;
    const int n = static_cast<int>(std::ceil((y1 - y0) / spacing_m));
    for (int i = 0; i <= n; ++i) out.push_back(PointAt(y0 + (y1 - y0) * i / n));
    return out;
}

const char* MapContentName(MapContent content) {
    return content == MapContent::kPaper ? "paper" : "full";
}

bool ParseMapContent(const std::string& name, MapContent* content) {
    if (name != "paper" && name != "full") return false;
    *content = name == "paper" ? MapContent::kPaper : MapContent::kFull;
    return true;
}

std::vector<Eigen::Vector3f> PriorMap::Cloud(double wire_spacing_m) const {
    std::vector<Eigen::Vector3f> out = towers;
    if (!wire_points.empty()) {
        out.insert(out.end(), wire_points.begin(), wire_points.end());
        return out;
    }
    for (const WireModel& w : wires) {
        for (const Eigen::Vector3d& p : w.Sample(wire_spacing_m)) out.push_back(p.cast<float>());
    }
    return out;
}

}  // namespace spanbench::localizer
