#include "core/Cavity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace plunge {

namespace {
// Ordered so that the largest wins where particles of several kinds reach a cell (the measures
// below tell only air, body and the rest apart): the cells combine over ranks by their maximum.
enum Cell : std::uint8_t { Air = 0, Wet = 1, Wall = 2, Body = 3 };
}

template <int Dim>
CavityMeasure<Dim> measureCavity(const ParticleSet<Dim>& ps, const CavitySettings<Dim>& s, const Vec<Dim>& bodyCentre,
                                 double bodyRadius, const Communicator* ranks) {
  if (!(s.cell > 0.0) || !(s.wetRadius > 0.0)) throw std::invalid_argument("cavity: cell size and wet radius must be positive");
  constexpr int V = Dim - 1;  // the vertical axis
  std::array<long, Dim> n{}, stride{};
  long total = 1;
  for (int d = 0; d < Dim; ++d) {
    if (!(s.hi[d] > s.lo[d])) throw std::invalid_argument("cavity: the window's upper corner must exceed its lower one");
    n[d] = static_cast<long>(std::ceil((s.hi[d] - s.lo[d]) / s.cell));
    stride[d] = total;
    total *= n[d];
  }
  auto centreOf = [&](long cell, int d) {
    return s.lo[d] + ((cell / stride[d]) % n[d] + 0.5) * s.cell;
  };
  std::vector<std::uint8_t> grid(total, Air);
  CavityMeasure<Dim> m;
  const double r2 = s.wetRadius * s.wetRadius;
  // The fraction of a particle's cell above the surface: a fluid particle's cell is a layer high, a
  // body particle's V^(1/Dim).
  const double layer = s.layerSpacing > 0 ? s.layerSpacing : s.spacing;
  auto above = [&](std::size_t a) {
    const double edge = ps.kindOf(a) == ParticleKind::Fluid && layer > 0 ? layer : std::pow(ps.volume(a), 1.0 / Dim);
    return std::clamp((ps.x(a, V) - s.surfaceLevel) / edge + 0.5, 0.0, 1.0);
  };
  // Stamp every owned particle's wet-radius ball: a cell takes the largest kind that reaches it.
  for (std::size_t a = 0; a < ps.nOwned; ++a) {
    const ParticleKind kind = ps.kindOf(a);
    const std::uint8_t value = kind == ParticleKind::Fluid ? Wet : kind == ParticleKind::Wall ? Wall : Body;
    bool inside = true;
    for (int d = 0; d < Dim; ++d) inside = inside && ps.x(a, d) >= s.lo[d] && ps.x(a, d) <= s.hi[d];
    if (inside && kind == ParticleKind::Body && ps.body(a) == s.body) m.bodyBelow += ps.volume(a) * (1.0 - above(a));
    if (kind == ParticleKind::Fluid) {
      if (inside) {
        m.raisedVolume += ps.volume(a) * above(a);
        m.splash = std::max(m.splash, ps.x(a, V) - s.surfaceLevel);
        double h2 = 0.0;
        for (int d = 0; d < V; ++d) h2 += std::pow(ps.x(a, d) - bodyCentre[d], 2);
        if (h2 < bodyRadius * bodyRadius) m.jet = std::max(m.jet, ps.x(a, V) - s.surfaceLevel);
      }
    }
    std::array<long, Dim> first, last;
    bool any = true;
    for (int d = 0; d < Dim; ++d) {
      first[d] = std::max(0L, static_cast<long>(std::floor((ps.x(a, d) - s.wetRadius - s.lo[d]) / s.cell)));
      last[d] = std::min(n[d] - 1, static_cast<long>(std::floor((ps.x(a, d) + s.wetRadius - s.lo[d]) / s.cell)));
      any = any && first[d] <= last[d];
    }
    if (!any) continue;
    std::array<long, Dim> i = first;
    while (true) {
      long cell = 0;
      double d2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        cell += i[d] * stride[d];
        d2 += std::pow(s.lo[d] + (i[d] + 0.5) * s.cell - ps.x(a, d), 2);
      }
      if (d2 <= r2) grid[cell] = std::max(grid[cell], value);
      int d = 0;
      for (; d < Dim; ++d) {  // the next cell of the box first..last
        if (++i[d] <= last[d]) break;
        i[d] = first[d];
      }
      if (d == Dim) break;
    }
  }
  if (ranks && ranks->size() > 1) {
    ranks->max(grid.data(), total);
    double sums[2] = {m.raisedVolume, m.bodyBelow}, highest[2] = {m.splash, m.jet};
    ranks->sum(sums, 2);
    ranks->max(highest, 2);
    m.raisedVolume = sums[0];
    m.bodyBelow = sums[1];
    m.splash = highest[0];
    m.jet = highest[1];
  }
  // Connected components of the air cells (face neighbours), breadth first.
  std::vector<int> label(total, -1);
  std::vector<long> queue;  // the cells of the component being labelled
  const double cellVolume = std::pow(s.cell, Dim);
  // The boundary correction: each air boundary lies (wet radius - inset) beyond the cells, the inset
  // half a spacing across a side boundary and half a layer across a horizontal one (faces normal to
  // the vertical), so each boundary face adds that times the face's area.
  const double shift = s.spacing > 0 ? s.wetRadius - 0.5 * s.spacing : 0.0;
  const double shiftV = s.spacing > 0 ? s.wetRadius - 0.5 * layer : 0.0;
  const double face = std::pow(s.cell, Dim - 1);
  // faces[0]: side faces, faces[1]: faces normal to the vertical.
  auto boundaryVolume = [&](const std::array<long, 2>& faces) { return (faces[0] * shift + faces[1] * shiftV) * face; };
  long bestAttached = 0;
  std::vector<long> widthLo(n[V], -1), widthHi(n[V], -1);
  std::vector<unsigned char> atmosphereCell(total, 0);
  for (long start = 0; start < total; ++start) {
    if (grid[start] != Air || label[start] >= 0) continue;
    const int id = static_cast<int>(start);
    queue.assign(1, start);
    label[start] = id;
    bool atmosphere = false, touchesBody = false, touchesBodyBelow = false;
    long top = start;
    std::array<long, 2> faces{}, facesBelow{};  // faces towards wet or solid cells (side, vertical)
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const long c = queue[q];
      const long iv = (c / stride[V]) % n[V];
      const bool below = centreOf(c, V) < s.surfaceLevel;
      if (iv == n[V] - 1) atmosphere = true;
      if (iv > (top / stride[V]) % n[V]) top = c;
      for (int d = 0; d < Dim; ++d) {
        const long id_ = (c / stride[d]) % n[d];
        for (int side = -1; side <= 1; side += 2) {
          if ((side < 0 && id_ == 0) || (side > 0 && id_ == n[d] - 1)) continue;
          const long nb = c + side * stride[d];
          if (grid[nb] == Body) {
            touchesBody = true;
            touchesBodyBelow = touchesBodyBelow || below;
          }
          if (grid[nb] != Air) {
            ++faces[d == V];
            if (below) ++facesBelow[d == V];
          }
          if (grid[nb] != Air || label[nb] >= 0) continue;
          label[nb] = id;
          queue.push_back(nb);
        }
      }
    }
    const long count = static_cast<long>(queue.size());
    if (atmosphere) {
      m.openVolume += boundaryVolume(facesBelow);
      m.connected = m.connected || touchesBodyBelow;  // the body touches the atmosphere below the surface
      for (const long c : queue) {
        atmosphereCell[c] = 1;
        if (centreOf(c, V) >= s.surfaceLevel) continue;
        m.openVolume += cellVolume;
        const long iv = (c / stride[V]) % n[V], ix = (c / stride[0]) % n[0];
        widthLo[iv] = widthLo[iv] < 0 ? ix : std::min(widthLo[iv], ix);
        widthHi[iv] = std::max(widthHi[iv], ix);
        m.bottom = std::max(m.bottom, s.surfaceLevel - centreOf(c, V));
      }
      continue;
    }
    if (count < s.minBubbleCells) continue;
    ++m.bubbles;
    m.closedVolume += count * cellVolume + boundaryVolume(faces);
    if (!touchesBody) continue;
    m.attachedVolume += count * cellVolume + boundaryVolume(faces);
    if (count > bestAttached) {
      bestAttached = count;
      for (int d = 0; d < Dim; ++d) m.sealPoint[d] = centreOf(top, d);
    }
  }
  // The axis level: up the body's vertical axis from its highest cell there to the first atmosphere cell.
  {
    long column = 0;
    bool inWindow = true;
    for (int d = 0; d < V; ++d) {
      const long i = static_cast<long>(std::floor((bodyCentre[d] - s.lo[d]) / s.cell));
      inWindow = inWindow && i >= 0 && i < n[d];
      column += std::clamp(i, 0L, n[d] - 1) * stride[d];
    }
    long iv = -1;
    for (long k = 0; k < n[V] && inWindow; ++k)
      if (grid[column + k * stride[V]] == Body) iv = k;
    m.axisLevel = std::numeric_limits<double>::quiet_NaN();
    for (long k = iv + 1; iv >= 0 && k < n[V]; ++k)
      if (atmosphereCell[column + k * stride[V]]) {
        m.axisLevel = s.lo[V] + k * s.cell - shiftV - s.surfaceLevel;  // the cell's lower face, corrected
        break;
      }
  }
  // The same boundary shift for the cavity's width (two boundaries) and bottom (one).
  for (long iv = 0; iv < n[V]; ++iv)
    if (widthLo[iv] >= 0) m.width = std::max(m.width, (widthHi[iv] - widthLo[iv] + 1) * s.cell + 2 * shift);
  if (m.openVolume > 0) m.bottom += 0.5 * s.cell + shiftV;  // from the lowest cell's centre to its boundary
  return m;
}

template CavityMeasure<2> measureCavity<2>(const ParticleSet<2>&, const CavitySettings<2>&, const Vec<2>&, double,
                                           const Communicator*);
template CavityMeasure<3> measureCavity<3>(const ParticleSet<3>&, const CavitySettings<3>&, const Vec<3>&, double,
                                           const Communicator*);

}  // namespace plunge
