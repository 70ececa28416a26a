#include "duo/sim/map_rectangles.hpp"

#include <map>
#include <utility>

namespace duo::sim {

std::vector<CellRect> merge_occupied_cells(const core::OccupancyGrid& grid) {
  std::vector<CellRect> done;
  // Rectangles still growing, keyed by their run (x0, width) in the row just scanned.
  std::map<std::pair<int, int>, CellRect> open;
  for (int iy = 0; iy < grid.height(); ++iy) {
    std::map<std::pair<int, int>, CellRect> next;
    for (int ix = 0; ix < grid.width();) {
      if (!grid.occupied(ix, iy)) {
        ++ix;
        continue;
      }
      const int x0 = ix;
      while (ix < grid.width() && grid.occupied(ix, iy)) ++ix;
      const std::pair<int, int> run{x0, ix - x0};
      auto it = open.find(run);
      if (it != open.end()) {
        CellRect grown = it->second;
        ++grown.height;
        next.emplace(run, grown);
        open.erase(it);
      } else {
        next.emplace(run, CellRect{x0, iy, ix - x0, 1});
      }
    }
    // Runs that did not continue into this row are finished.
    for (auto& [run, rect] : open) done.push_back(rect);
    open = std::move(next);
  }
  for (auto& [run, rect] : open) done.push_back(rect);
  return done;
}

}  // namespace duo::sim
