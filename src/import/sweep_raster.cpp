#include "aoplan/import/sweep_raster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aoplan::import {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
// Rays a hit must have inside the other part's outline on each side, at half a tolerance apart:
// overlaps up to about a tolerance deep are forgiven.
constexpr std::size_t reach = 3;

// The nearest and farthest hit of one part on each ray of a window (+inf and -inf: no hit).
struct Depths {
    std::vector<double> near, far;
    explicit Depths(std::size_t rays) : near(rays, inf), far(rays, -inf) {}
    void add(std::size_t r, double s) {
        near[r] = std::min(near[r], s);
        far[r] = std::max(far[r], s);
    }
};

struct Grid {
    Eigen::Vector2d origin;  // ray (0, 0)
    double spacing = 0;
    std::size_t nu = 0, nv = 0;
    [[nodiscard]] std::size_t rays() const { return nu * nv; }
};

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Triangle interiors: every ray through the triangle.
void fill_triangle(const Eigen::Vector3d& q0, const Eigen::Vector3d& q1, const Eigen::Vector3d& q2, const Grid& g, Depths& out) {
    const Eigen::Vector2d p0 = q0.head<2>(), p1 = q1.head<2>(), p2 = q2.head<2>();
    const double area2 = cross2(p1 - p0, p2 - p0);
    // Seen edge on, a triangle covers no ray: its edges leave the trace.
    const double scale = (p1 - p0).squaredNorm() + (p2 - p0).squaredNorm() + (p2 - p1).squaredNorm();
    if (std::abs(area2) <= 1e-12 * scale) return;
    const double h = g.spacing;
    const double k0 = std::ceil((std::min({p0.x(), p1.x(), p2.x()}) - g.origin.x()) / h);
    const double k1 = std::floor((std::max({p0.x(), p1.x(), p2.x()}) - g.origin.x()) / h);
    const double l0 = std::ceil((std::min({p0.y(), p1.y(), p2.y()}) - g.origin.y()) / h);
    const double l1 = std::floor((std::max({p0.y(), p1.y(), p2.y()}) - g.origin.y()) / h);
    const double nu = static_cast<double>(g.nu), nv = static_cast<double>(g.nv);
    if (k1 < 0 || l1 < 0 || k0 >= nu || l0 >= nv || k0 > k1 || l0 > l1) return;
    const auto ku0 = static_cast<std::size_t>(std::max(k0, 0.0));
    const auto ku1 = static_cast<std::size_t>(std::min(k1, nu - 1));
    const auto lv0 = static_cast<std::size_t>(std::max(l0, 0.0));
    const auto lv1 = static_cast<std::size_t>(std::min(l1, nv - 1));
    const double inv = 1.0 / area2;
    constexpr double slack = -1e-9;  // a ray on a shared edge belongs to both triangles
    for (std::size_t l = lv0; l <= lv1; ++l) {
        const double cv = g.origin.y() + static_cast<double>(l) * h;
        for (std::size_t k = ku0; k <= ku1; ++k) {
            const Eigen::Vector2d c(g.origin.x() + static_cast<double>(k) * h, cv);
            const double w0 = cross2(p2 - p1, c - p1) * inv;
            const double w1 = cross2(p0 - p2, c - p2) * inv;
            const double w2 = 1.0 - w0 - w1;
            if (w0 < slack || w1 < slack || w2 < slack) continue;
            out.add(l * g.nu + k, w0 * q0.z() + w1 * q1.z() + w2 * q2.z());
        }
    }
}

// Triangle edges: points every half ray spacing, each on its nearest ray.
void trace_edge(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Grid& g, Depths& out) {
    const Eigen::Vector2d pa = (a.head<2>() - g.origin) / g.spacing, pb = (b.head<2>() - g.origin) / g.spacing;
    const double nu = static_cast<double>(g.nu), nv = static_cast<double>(g.nv);
    // Skip edges wholly outside the grid.
    if (std::max(pa.x(), pb.x()) < -0.5 || std::min(pa.x(), pb.x()) > nu - 0.5 || std::max(pa.y(), pb.y()) < -0.5 ||
        std::min(pa.y(), pb.y()) > nv - 0.5)
        return;
    const auto steps = static_cast<std::size_t>(std::ceil(2.0 * (pb - pa).lpNorm<Eigen::Infinity>()));
    for (std::size_t k = 0; k <= steps; ++k) {
        const double t = steps == 0 ? 0.0 : static_cast<double>(k) / static_cast<double>(steps);
        const Eigen::Vector2d p = pa + t * (pb - pa);
        const double ru = std::round(p.x()), rv = std::round(p.y());
        if (ru < 0 || rv < 0 || ru >= nu || rv >= nv) continue;
        const double s = a.z() + t * (b.z() - a.z());
        out.add(static_cast<std::size_t>(rv) * g.nu + static_cast<std::size_t>(ru), s);
        if (steps == 0) out.add(static_cast<std::size_t>(rv) * g.nu + static_cast<std::size_t>(ru), b.z());
    }
}

// The least (or, with `largest`, the greatest) value over each ray's (2 reach + 1)^2
// neighbourhood; rays whose neighbourhood leaves the grid get `outside`.
std::vector<double> neighbourhood(const std::vector<double>& in, const Grid& g, bool largest, double outside) {
    auto pick = [largest](double x, double y) { return largest ? std::max(x, y) : std::min(x, y); };
    std::vector<double> rows(in.size(), outside), out(in.size(), outside);
    for (std::size_t l = 0; l < g.nv; ++l)
        for (std::size_t k = reach; k + reach < g.nu; ++k) {
            double m = in[l * g.nu + k - reach];
            for (std::size_t e = k - reach + 1; e <= k + reach; ++e) m = pick(m, in[l * g.nu + e]);
            rows[l * g.nu + k] = m;
        }
    for (std::size_t l = reach; l + reach < g.nv; ++l)
        for (std::size_t k = 0; k < g.nu; ++k) {
            double m = rows[(l - reach) * g.nu + k];
            for (std::size_t e = l - reach + 1; e <= l + reach; ++e) m = pick(m, rows[e * g.nu + k]);
            out[l * g.nu + k] = m;
        }
    return out;
}

// `mover` translated along +d runs into `obstacle`: a hit of the mover with the obstacle's
// surface ahead by more than `tol` on its whole neighbourhood, or a hit of the obstacle with
// the mover's surface behind by more than `tol` on its whole neighbourhood.
bool runs_into(const Depths& mover, const Depths& obstacle, const Grid& g, double tol) {
    const std::vector<double> obstacle_far = neighbourhood(obstacle.far, g, false, -inf);
    for (std::size_t r = 0; r < g.rays(); ++r)
        if (mover.near[r] < inf && obstacle_far[r] > mover.near[r] + tol) return true;
    const std::vector<double> mover_near = neighbourhood(mover.near, g, true, inf);
    for (std::size_t r = 0; r < g.rays(); ++r)
        if (obstacle.far[r] > -inf && mover_near[r] < obstacle.far[r] - tol) return true;
    return false;
}

}  // namespace

SweepRaster::SweepRaster(const std::vector<TriangleMesh>& meshes, const Eigen::Vector3d& direction) : meshes_(meshes) {
    const Eigen::Vector3d d = direction.normalized();
    // Any two unit vectors completing d to a right-handed frame.
    const Eigen::Vector3d helper = std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d u = d.cross(helper).normalized();
    const Eigen::Vector3d v = d.cross(u);
    projected_.reserve(meshes.size());
    for (const TriangleMesh& m : meshes) {
        Projected p;
        p.points.reserve(m.vertices.size());
        for (const auto& x : m.vertices) p.points.emplace_back(x.dot(u), x.dot(v), x.dot(d));
        for (const auto& t : m.triangles)
            for (auto k : t) p.box.extend(p.points[k].head<2>());
        projected_.push_back(std::move(p));
    }
}

SweepVerdict SweepRaster::test(std::size_t a, std::size_t b, const SweepSettings& settings) const {
    const Projected& pa = projected_[a];
    const Projected& pb = projected_[b];
    if (pa.box.isEmpty() || pb.box.isEmpty()) return {};
    Eigen::AlignedBox2d window = pa.box.intersection(pb.box);
    if (window.isEmpty()) return {};
    Grid g;
    g.spacing = settings.tolerance / 2;
    // Room for the neighbourhoods of hits on the window's rim.
    auto grow = [&](double by) {
        Eigen::AlignedBox2d w = window;
        w.min() -= Eigen::Vector2d::Constant(by);
        w.max() += Eigen::Vector2d::Constant(by);
        return w;
    };
    Eigen::AlignedBox2d grown = grow((reach + 1) * g.spacing);
    // Coarser until the grid fits: the margin grows with the spacing, so a thin window (parts
    // side by side) needs several rounds; each at least squares the gap's root away.
    for (;;) {
        const double needed = (grown.sizes().x() / g.spacing + 1) * (grown.sizes().y() / g.spacing + 1);
        if (needed <= static_cast<double>(settings.max_rays)) break;
        g.spacing *= std::max(std::sqrt(needed / static_cast<double>(settings.max_rays)), 1.01);
        grown = grow((reach + 1) * g.spacing);
    }
    g.nu = static_cast<std::size_t>(std::floor(grown.sizes().x() / g.spacing)) + 1;
    g.nv = static_cast<std::size_t>(std::floor(grown.sizes().y() / g.spacing)) + 1;
    g.origin = grown.min();

    Depths da(g.rays()), db(g.rays());
    for (auto [mesh, points, depths] : {std::tuple{&meshes_[a], &pa.points, &da}, std::tuple{&meshes_[b], &pb.points, &db}})
        for (const auto& t : mesh->triangles) {
            const Eigen::Vector3d& q0 = (*points)[t[0]];
            const Eigen::Vector3d& q1 = (*points)[t[1]];
            const Eigen::Vector3d& q2 = (*points)[t[2]];
            fill_triangle(q0, q1, q2, g, *depths);
            trace_edge(q0, q1, g, *depths);
            trace_edge(q1, q2, g, *depths);
            trace_edge(q2, q0, g, *depths);
        }
    const double tol = settings.tolerance;
    // a along -d runs into b exactly when b along +d runs into a.
    return {runs_into(da, db, g, tol), runs_into(db, da, g, tol), g.rays()};
}

}  // namespace aoplan::import
