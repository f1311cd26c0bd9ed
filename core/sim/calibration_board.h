// The simulator's calibration board: a board (core/calibration/board.h) drawn as a texture on a
// flat panel with a white margin, held at the scenario's stations (scenario.h,
// CalibrationBoardSpec). Board frame as in board.h: x along a row, y down a column, z into the
// board, origin at the board's outer corner. Immutable after construction; thread-safe to share.
#pragma once

#include <optional>

#include <Eigen/Geometry>

#include "core/calibration/board.h"
#include "core/sim/mesh.h"
#include "core/sim/scenario.h"
#include "core/sim/texture.h"

namespace ag::sim {

class CalibrationBoard {
 public:
  explicit CalibrationBoard(const CalibrationBoardSpec& spec);

  const calib::BoardSpec& Board() const { return board_; }
  const Mesh& Panel() const { return panel_; }  // in the board frame, its front facing -z
  const Texture& Face() const { return texture_; }
  // The board's pose at time t: the station in force (the last one with t_s <= t), or the first
  // station before it.
  Eigen::Isometry3d WorldFromBoard(double t_s) const;
  // The station in force at t (index into the spec's stations).
  std::size_t StationAt(double t_s) const;
  const CalibrationBoardSpec& Spec() const { return spec_; }
  // The texture's resolution, texels per square. The largest board a spec allows (44x44 squares
  // of 7x7 markers a fifth of a square wide) gives a texture of about 4100 texels a side.
  static int TexelsPerSquare(const calib::BoardSpec& board);

 private:
  CalibrationBoardSpec spec_;
  calib::BoardSpec board_;
  Mesh panel_;
  Texture texture_;
};

}  // namespace ag::sim
