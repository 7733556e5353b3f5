#pragma once
// The room of a scene as triangle meshes for the renderer.
#include <vector>

#include "mvskel/sim/mesh.hpp"
#include "mvskel/sim/scene/scene.hpp"

namespace mvskel::sim::render {

// Floor (checkered tiles of the floor colour and a darker shade, 0.5 m), the four walls facing
// inwards (in 1 m panels of slightly varying shade, with a darker skirting board) when room.walls,
// and every furniture box (five faces, outward, top a little lighter). All parts BodyPart::None,
// windings counter-clockwise seen from the side the normals point to. No ceiling: rays above the
// walls see nothing (depth 0), like a ceiling beyond the sensor's range. Throws InputError for a
// non-positive room size or wall height or box size.
std::vector<TriangleMesh> build_room_meshes(const scene::Room& room);

}  // namespace mvskel::sim::render
