#pragma once
// trajectory.mat: a run for MATLAB and Octave, written with libmatio as a
// level-5 MAT file (zlib-compressed, MATLAB's `-v7`), `load`able as is:
//
//   d = load('trajectory.mat');
//   r = d.robots(1);  plot(r.x, r.y);  stairs(r.t, r.mode);
//
// Variables:
//   robots   1×N struct array, one element per robot, in the order of their
//            first row in trajectory.csv. Fields:
//              name            char row
//              t x y theta v w n×1 double: the robot's rows of trajectory.csv
//                              in file order (SI units, DESIGN.md point 9;
//                              v, w held from t to the next sample)
//              mode            n×1 double, 0 = viable (z0), 1 = not_viable (z1)
//              behavior        n×1 double, 1-based index into behavior_names
//              behavior_names  k×1 cell of char rows, in order of first use
//   events   1×1 struct: t (E×1 double), robot, kind, detail (E×1 cells of char)
//   sets     1×M struct array (the snapshots of sets.json, in order): robot,
//            behavior, role ('soft' | 'hard') char rows; t double; vertices
//            K×2 double (counter-clockwise, x in column 1); unbounded logical;
//            clip 1×4 double [x_min y_min x_max y_max] (zeros when bounded)
//   viabot   1×1 struct: format 'viabot-trace', version 1, mode_names
//            {'viable'; 'not_viable'} (mode + 1 indexes it)
//
// Doubles are stored as IEEE-754 binary64, so they equal those of the CSV bit
// for bit. Text is stored as MATLAB stores char, UTF-16 (miUINT16), converted
// from viabot's UTF-8 (an invalid byte would become U+FFFD). A level-5 variable holds at most
// 2^31 bytes; a larger run fails with IoFailure naming the variable (use the
// CSV or trajectory.json for it).
#include <filesystem>
#include <string_view>

#include "viabot/io/output_reader.hpp"
#include "viabot/io/output_writer.hpp"

namespace viabot {

inline constexpr std::string_view kTraceMatName = "trajectory.mat";

/// Writes the variables above as `dir/trajectory.mat`, atomically (libmatio
/// writes a hidden temporary, renamed when complete). Throws
/// NonFiniteValueError for a non-finite number, IoFailure if libmatio fails.
void write_trace_mat(OutputDirectory& dir, const RunOutput& run);

}  // namespace viabot
