#pragma once
// Collision checking of a robot against itself and a scene of objects (FCL inside; no FCL type here).
#include "nullspace_studio/collision/collision_matrix.h"
#include "nullspace_studio/kinematics/kinematics.h"

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace nss {

// An obstacle in the frame of the chain's base link: a primitive or a mesh.
struct SceneObject
{
    std::string name;
    Pose pose;
    LinkShape shape;
};

// Reads SCENE.json: {"objects": [{"name", "pose": [x,y,z,qx,qy,qz,qw], and one of "box": [sx,sy,sz],
// "cylinder": [radius, length], "sphere": radius, "mesh": "file" (+ "mesh_units")}]}; InputError on bad input.
std::vector<SceneObject> readScene(const std::string& path);

// A failure reason naming a colliding pair, "collision A - B", and the names it holds (none for
// another reason).
std::string collisionReason(const std::pair<std::string, std::string>& pair);
std::vector<std::string> collidingNames(const std::string& reason);

class CollisionWorld
{
public:
    // The robot's pairs that `allowed` names (its collision matrix: robotAllowedCollisions) are never
    // checked against each other; without one, the adjacent pairs and those touching at rest
    // (basicAllowedCollisions). Every robot-object pair is checked.
    CollisionWorld(const KinematicChain& chain, const std::vector<SceneObject>& scene, const AllowedCollisions* allowed = nullptr);
    ~CollisionWorld();
    CollisionWorld(const CollisionWorld&) = delete;
    CollisionWorld& operator=(const CollisionWorld&) = delete;

    // The first colliding pair (link or object names) for the chain's joint values, if any.
    std::optional<std::pair<std::string, std::string>> firstCollision(const Eigen::VectorXd& q) const;
    // How far apart each checked pair is that the chain's variables move (negative: how deep they
    // penetrate), with its gradient in the variables: one entry per such pair, in a fixed order, so that a
    // solver can keep them as inequality constraints (distance >= margin). Pairs farther apart than
    // `within` (by their bounding spheres) report `within` and a zero gradient.
    struct Clearance
    {
        double distance = 0;
        Eigen::VectorXd gradient;
        bool self = false;  // two links of the robot (else a link and a scene object)
    };
    std::vector<Clearance> clearances(const Eigen::VectorXd& q, double within) const;
    // Every checked pair colliding at q, with its clearance (how deep, the gradient that parts them: zero
    // for a pair the chain's variables do not move): what a solver pushes apart, at the cost of one
    // collision check and a contact per colliding pair (not a distance per near pair as clearances()).
    struct Contact
    {
        std::string first, second;
        Clearance clearance;
    };
    std::vector<Contact> collisions(const Eigen::VectorXd& q) const;
    // The first scene object that the parts the TCP carries rigidly (the tip link and the links fixed
    // to it, fingers at rest) meet when the TCP is at `tcp` (in the base frame), as (link, object): such
    // a pose is no solution whatever the joints. Costs a few shape checks, no kinematics.
    std::optional<std::pair<std::string, std::string>> carriedCollision(const Pose& tcp) const;
    size_t clearanceCount() const;  // clearances()'s size
    size_t checkedPairs() const;
    const std::vector<std::string>& warnings() const;  // robot meshes that could not be loaded

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

} // namespace nss
