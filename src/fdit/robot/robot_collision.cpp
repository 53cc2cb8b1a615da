#include "fdit/robot/robot_collision.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fdit::robot {
namespace {

// One FCL object: a primitive of a body. Robot shapes follow their link (`link` >= 0).
struct Shape {
  int link = -1;            // the link whose pose moves it; -1: static
  Eigen::Isometry3d local;  // in the link's frame (or the world's)
  std::unique_ptr<fcl::CollisionObjectd> object;
  Eigen::Vector3d lo, hi;  // its world AABB, kept here so the overlap test inlines
  // A cheap exact filter before FCL: boxes as oriented boxes (half extents), everything else by
  // its bounding sphere about the primitive's centre.
  bool is_box = false;
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  double radius = 0;
  Eigen::Vector3d centre() const { return object->getTranslation(); }
};

// A link, the carried box or a world box, with the primitives that make it up. A robot body is
// placed lazily: most pairs are ruled out by its bounding sphere before its shapes are moved.
struct Body {
  BodyId id;
  int link = -1;  // the link that moves it; -1 for the world
  std::vector<int> shapes;
  Eigen::Vector3d centre_local = Eigen::Vector3d::Zero();  // bounding sphere, link frame
  double reach = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // the sphere centre at the current query
  std::uint64_t placed = 0;                          // query stamp its shapes were moved for
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();      // world boxes: their AABB
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();
};

// Whether the sphere reaches the oriented box (exact: the nearest box point is the clamp).
bool sphereReachesBox(const Eigen::Vector3d& c, double r, const Shape& box) {
  const Eigen::Vector3d local = box.object->getRotation().transpose() * (c - box.centre());
  const Eigen::Vector3d nearest = local.cwiseMax(-box.half).cwiseMin(box.half);
  return (local - nearest).squaredNorm() <= r * r;
}

bool sphereReachesAabb(const Eigen::Vector3d& c, double r, const Eigen::Vector3d& lo,
                       const Eigen::Vector3d& hi) {
  return (c - c.cwiseMax(lo).cwiseMin(hi)).squaredNorm() <= r * r;
}

// False only when the two shapes certainly do not touch.
bool mayTouch(const Shape& a, const Shape& b) {
  if (a.is_box && b.is_box) return true;  // FCL's box-box test is already cheap
  if (a.is_box) return sphereReachesBox(b.centre(), b.radius, a);
  if (b.is_box) return sphereReachesBox(a.centre(), a.radius, b);
  const double r = a.radius + b.radius;
  return (a.centre() - b.centre()).squaredNorm() <= r * r;
}

bool overlap(const Shape& a, const Shape& b) {
  return (a.lo.array() <= b.hi.array()).all() && (b.lo.array() <= a.hi.array()).all();
}

// A URDF capsule is a cylinder plus a sphere of its radius on each end cap; that union is
// exactly an FCL capsule, which costs one narrow-phase test instead of three. Returns the
// indices of the two spheres that complete `cylinder` into a capsule, or {-1, -1}.
std::pair<int, int> capsuleEnds(const std::vector<Primitive>& shapes, std::size_t cylinder,
                                const std::vector<bool>& used) {
  const Primitive& c = shapes[cylinder];
  const double r = c.size.x(), half = 0.5 * c.size.z();
  const double tol = 1e-9 * std::max(1.0, half);
  int ends[2] = {-1, -1};
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d at = c.origin * Eigen::Vector3d(0, 0, side == 0 ? -half : half);
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      const Primitive& s = shapes[i];
      if (used[i] || s.kind != Primitive::Kind::kSphere || static_cast<int>(i) == ends[0]) continue;
      if (std::abs(s.size.x() - r) <= tol && (s.origin.translation() - at).norm() <= tol) {
        ends[side] = static_cast<int>(i);
        break;
      }
    }
  }
  if (ends[0] < 0 || ends[1] < 0) return {-1, -1};
  return {ends[0], ends[1]};
}

std::shared_ptr<fcl::CollisionGeometryd> fclGeometry(const Primitive& p) {
  switch (p.kind) {
    case Primitive::Kind::kBox:
      return std::make_shared<fcl::Boxd>(p.size.x(), p.size.y(), p.size.z());
    case Primitive::Kind::kCylinder:
      return std::make_shared<fcl::Cylinderd>(p.size.x(), p.size.z());
    case Primitive::Kind::kSphere:
      return std::make_shared<fcl::Sphered>(p.size.x());
  }
  return nullptr;
}

}  // namespace

struct RobotCollision::Impl {
  const RobotTask& task;
  // Mutable: every query moves the robot's shapes to the configuration asked about.
  mutable std::vector<Shape> shapes;
  mutable std::vector<Body> bodies;
  std::vector<int> group;  // per link: the first link of its rigid (fixed-joint) part
  std::vector<std::pair<int, int>> adjacent_groups;
  std::vector<std::pair<int, int>> pairs;  // body pairs to test
  mutable std::size_t last_hit = 0;        // tested first next time: neighbours often share it
  mutable std::uint64_t stamp = 0;         // the current query
  mutable const LinkPoses* poses = nullptr;

  explicit Impl(const RobotTask& t) : task(t) {
    const auto& model = task.model;
    group.resize(model.links().size());
    group[0] = 0;
    for (const Joint& j : model.joints()) {
      const auto child = static_cast<std::size_t>(j.child);
      group[child] =
          j.type == Joint::Type::kFixed ? group[static_cast<std::size_t>(j.parent)] : j.child;
      if (j.type != Joint::Type::kFixed) {
        adjacent_groups.emplace_back(group[static_cast<std::size_t>(j.parent)], j.child);
      }
    }
    for (std::size_t l = 0; l < model.links().size(); ++l) {
      if (!model.links()[l].collision.empty()) addLink(static_cast<int>(l));
    }
    if (task.carried) {
      const CarriedBox& c = *task.carried;
      const int b = addBody({BodyId::Kind::kCarried, 0}, c.link_index);
      addShape(b, c.offset.transform(),
               std::make_shared<fcl::Boxd>(c.size.x(), c.size.y(), c.size.z()));
    }
    for (std::size_t w = 0; w < task.world.size(); ++w) {
      const WorldBox& wb = task.world[w];
      const int b = addBody({BodyId::Kind::kWorld, static_cast<int>(w)}, -1);
      addShape(b, wb.pose.transform(),
               std::make_shared<fcl::Boxd>(wb.size.x(), wb.size.y(), wb.size.z()));
      bodies[static_cast<std::size_t>(b)].lo = shapes.back().lo;
      bodies[static_cast<std::size_t>(b)].hi = shapes.back().hi;
    }
    for (Body& b : bodies) boundingSphere(b);
    for (std::size_t a = 0; a < bodies.size(); ++a) {
      for (std::size_t b = a + 1; b < bodies.size(); ++b) {
        if (checks(bodies[a].id, bodies[b].id)) pairs.emplace_back(a, b);
      }
    }
    // The carried box against the world first: in a shelf task it is what usually hits.
    std::stable_partition(pairs.begin(), pairs.end(), [&](const auto& p) {
      return bodies[static_cast<std::size_t>(p.first)].id.kind == BodyId::Kind::kCarried;
    });
  }

  int addBody(BodyId id, int link) {
    Body b;
    b.id = id;
    b.link = link;
    bodies.push_back(std::move(b));
    return static_cast<int>(bodies.size()) - 1;
  }

  void addLink(int l) {
    const auto& prims = task.model.links()[static_cast<std::size_t>(l)].collision;
    const int b = addBody({BodyId::Kind::kLink, l}, l);
    std::vector<bool> used(prims.size(), false);
    for (std::size_t i = 0; i < prims.size(); ++i) {
      if (prims[i].kind != Primitive::Kind::kCylinder) continue;
      const auto [s0, s1] = capsuleEnds(prims, i, used);
      if (s0 < 0) continue;
      used[i] = used[static_cast<std::size_t>(s0)] = used[static_cast<std::size_t>(s1)] = true;
      addShape(b, prims[i].origin,
               std::make_shared<fcl::Capsuled>(prims[i].size.x(), prims[i].size.z()));
    }
    for (std::size_t i = 0; i < prims.size(); ++i) {
      if (!used[i]) addShape(b, prims[i].origin, fclGeometry(prims[i]));
    }
  }

  void addShape(int body, const Eigen::Isometry3d& local,
                std::shared_ptr<fcl::CollisionGeometryd> geometry) {
    Shape s;
    if (const auto* box = dynamic_cast<const fcl::Boxd*>(geometry.get())) {
      s.is_box = true;
      s.half = 0.5 * box->side;
      s.radius = s.half.norm();
    } else if (const auto* cap = dynamic_cast<const fcl::Capsuled*>(geometry.get())) {
      s.radius = cap->radius + 0.5 * cap->lz;
    } else if (const auto* cyl = dynamic_cast<const fcl::Cylinderd*>(geometry.get())) {
      s.radius = std::hypot(cyl->radius, 0.5 * cyl->lz);
    } else if (const auto* sphere = dynamic_cast<const fcl::Sphered*>(geometry.get())) {
      s.radius = sphere->radius;
    }
    s.link = bodies[static_cast<std::size_t>(body)].link;
    s.local = local;
    s.object = std::make_unique<fcl::CollisionObjectd>(std::move(geometry), local);
    s.object->computeAABB();
    s.lo = s.object->getAABB().min_;
    s.hi = s.object->getAABB().max_;
    bodies[static_cast<std::size_t>(body)].shapes.push_back(static_cast<int>(shapes.size()));
    shapes.push_back(std::move(s));
  }

  // A sphere about the mean of the shape centres that holds every shape's bounding sphere.
  void boundingSphere(Body& b) const {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int si : b.shapes) c += shapes[static_cast<std::size_t>(si)].local.translation();
    c /= static_cast<double>(b.shapes.size());
    double reach = 0;
    for (int si : b.shapes) {
      const Shape& s = shapes[static_cast<std::size_t>(si)];
      reach = std::max(reach, (s.local.translation() - c).norm() + s.radius);
    }
    b.centre_local = c;
    b.reach = reach;
  }

  int bodyGroup(BodyId b) const {
    if (b.kind == BodyId::Kind::kCarried) {
      return group[static_cast<std::size_t>(task.carried->link_index)];
    }
    return group[static_cast<std::size_t>(b.index)];
  }

  bool checks(BodyId a, BodyId b) const {
    const bool wa = a.kind == BodyId::Kind::kWorld, wb = b.kind == BodyId::Kind::kWorld;
    if (wa && wb) return false;
    if (wa || wb) return true;
    const int ga = bodyGroup(a), gb = bodyGroup(b);
    if (ga == gb) return false;
    for (const auto& [p, c] : adjacent_groups) {
      if ((p == ga && c == gb) || (p == gb && c == ga)) return false;
    }
    return true;
  }

  // Starts a query at these link poses: only the bodies' bounding spheres move now.
  void begin(const LinkPoses& p) const {
    poses = &p;
    ++stamp;
    for (Body& b : bodies) {
      if (b.link >= 0) b.centre = p[static_cast<std::size_t>(b.link)] * b.centre_local;
    }
  }

  void place(Body& b) const {
    if (b.link < 0 || b.placed == stamp) return;
    b.placed = stamp;
    const Eigen::Isometry3d& pose = (*poses)[static_cast<std::size_t>(b.link)];
    for (int si : b.shapes) {
      Shape& s = shapes[static_cast<std::size_t>(si)];
      s.object->setTransform(pose * s.local);
      s.object->computeAABB();
      s.lo = s.object->getAABB().min_;
      s.hi = s.object->getAABB().max_;
    }
  }

  bool touches(std::size_t pair) const {
    Body& a = bodies[static_cast<std::size_t>(pairs[pair].first)];
    Body& b = bodies[static_cast<std::size_t>(pairs[pair].second)];
    if (b.link < 0) {
      if (!sphereReachesAabb(a.centre, a.reach, b.lo, b.hi)) return false;
    } else {
      const double r = a.reach + b.reach;
      if ((a.centre - b.centre).squaredNorm() > r * r) return false;
    }
    place(a);
    place(b);
    for (int ia : a.shapes) {
      const Shape& sa = shapes[static_cast<std::size_t>(ia)];
      for (int ib : b.shapes) {
        const Shape& sb = shapes[static_cast<std::size_t>(ib)];
        if (!overlap(sa, sb) || !mayTouch(sa, sb)) continue;
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        if (fcl::collide(sa.object.get(), sb.object.get(), request, result) > 0) return true;
      }
    }
    return false;
  }
};

RobotCollision::RobotCollision(const RobotTask& task) : impl_(std::make_unique<Impl>(task)) {}
RobotCollision::~RobotCollision() = default;

bool RobotCollision::inCollision(const LinkPoses& poses) const {
  const Impl& m = *impl_;
  m.begin(poses);
  if (m.pairs.empty()) return false;
  if (m.touches(m.last_hit)) return true;
  for (std::size_t i = 0; i < m.pairs.size(); ++i) {
    if (i != m.last_hit && m.touches(i)) {
      m.last_hit = i;
      return true;
    }
  }
  return false;
}

std::vector<Contact> RobotCollision::contacts(const LinkPoses& poses) const {
  const Impl& m = *impl_;
  m.begin(poses);
  std::vector<Contact> out;
  for (std::size_t i = 0; i < m.pairs.size(); ++i) {
    if (m.touches(i)) {
      out.push_back({m.bodies[static_cast<std::size_t>(m.pairs[i].first)].id,
                     m.bodies[static_cast<std::size_t>(m.pairs[i].second)].id});
    }
  }
  return out;
}

double RobotCollision::distance(const LinkPoses& poses, BodyId a, BodyId b) const {
  const Impl& m = *impl_;
  m.begin(poses);
  double best = std::numeric_limits<double>::infinity();
  for (Body& ba : m.bodies) {
    if (!(ba.id == a)) continue;
    for (Body& bb : m.bodies) {
      if (!(bb.id == b)) continue;
      m.place(ba);
      m.place(bb);
      for (int ia : ba.shapes) {
        for (int ib : bb.shapes) {
          fcl::DistanceRequestd request;
          fcl::DistanceResultd result;
          const double d =
              fcl::distance(m.shapes[static_cast<std::size_t>(ia)].object.get(),
                            m.shapes[static_cast<std::size_t>(ib)].object.get(), request, result);
          best = std::min(best, std::max(0.0, d));  // FCL gives -1 for overlapping shapes
        }
      }
    }
  }
  return best;
}

bool RobotCollision::checksPair(BodyId a, BodyId b) const {
  return impl_->checks(a, b);
}

}  // namespace fdit::robot
