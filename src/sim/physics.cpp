// Bullet settling (see physics.hpp). All Bullet objects of one simulation live in a World and die
// with it; nothing is shared between calls, so concurrent settle() calls are independent.
#include "sim/physics.hpp"

#include "core/error.hpp"

#include <btBulletDynamicsCommon.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>

namespace srp::sim {

Eigen::Vector3d mesh_centroid(const Mesh& mesh) {
  // Sum of signed tetrahedra (origin, a, b, c): exact for a closed, consistently oriented mesh.
  double volume = 0;
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    weighted += v * (a + b + c) / 4.0;
  }
  const Eigen::AlignedBox3d box = mesh.bounds();
  const double box_volume = box.volume();
  if (volume > 1e-3 * box_volume && volume > 0) return weighted / volume;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices) mean += v.cast<double>();
  return mesh.vertices.empty() ? mean : Eigen::Vector3d(mean / double(mesh.vertices.size()));
}

namespace {

double mesh_volume(const Mesh& mesh) {
  double volume = 0;
  for (const auto& t : mesh.triangles)
    volume += mesh.vertices[t[0]].cast<double>().dot(
                  mesh.vertices[t[1]].cast<double>().cross(mesh.vertices[t[2]].cast<double>())) /
              6.0;
  return volume;
}

btTransform to_bt(const Pose& pose) {
  const Eigen::Matrix3d r = pose.linear();
  const Eigen::Vector3d t = pose.translation();
  btMatrix3x3 basis(btScalar(r(0, 0)), btScalar(r(0, 1)), btScalar(r(0, 2)), btScalar(r(1, 0)),
                    btScalar(r(1, 1)), btScalar(r(1, 2)), btScalar(r(2, 0)), btScalar(r(2, 1)),
                    btScalar(r(2, 2)));
  return btTransform(basis, btVector3(btScalar(t.x()), btScalar(t.y()), btScalar(t.z())));
}

Pose from_bt(const btTransform& tf) {
  Pose pose = Pose::Identity();
  const btMatrix3x3& b = tf.getBasis();
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = double(b[i][j]);
  // Re-orthonormalise: Bullet's float basis drifts by ~1e-7, which the writers would print.
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d q = svd.matrixU() * svd.matrixV().transpose();
  if (q.determinant() < 0) {
    Eigen::Matrix3d u = svd.matrixU();
    u.col(2) = -u.col(2);
    q = u * svd.matrixV().transpose();
  }
  pose.linear() = q;
  const btVector3& o = tf.getOrigin();
  pose.translation() = Eigen::Vector3d(double(o.x()), double(o.y()), double(o.z()));
  return pose;
}

struct World {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btTriangleIndexVertexArray>> arrays;
  std::vector<std::vector<int>> indices;
  std::vector<std::vector<btScalar>> coords;
  std::vector<std::unique_ptr<btDefaultMotionState>> states;
  std::vector<std::unique_ptr<btRigidBody>> bodies;

  ~World() {
    for (auto it = bodies.rbegin(); it != bodies.rend(); ++it) world.removeRigidBody(it->get());
  }

  btRigidBody* add_body(btCollisionShape* shape, double mass, const btTransform& tf, int index,
                        double friction) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(btScalar(mass), inertia);
    states.push_back(std::make_unique<btDefaultMotionState>(tf));
    btRigidBody::btRigidBodyConstructionInfo info(btScalar(mass), states.back().get(), shape, inertia);
    info.m_friction = btScalar(friction);
    info.m_rollingFriction = btScalar(0.002);
    info.m_spinningFriction = btScalar(0.002);
    info.m_restitution = 0;
    info.m_linearDamping = btScalar(0.05);
    info.m_angularDamping = btScalar(0.2);
    bodies.push_back(std::make_unique<btRigidBody>(info));
    btRigidBody* body = bodies.back().get();
    body->setUserIndex(index);
    if (mass > 0) body->setActivationState(DISABLE_DEACTIVATION);  // our own rest test decides
    world.addRigidBody(body);
    return body;
  }

  bool polyhedral = false;
  btCollisionShape* hull_shape(const Mesh& mesh, const Eigen::Vector3d& com, double margin) {
    std::vector<double> pts;
    pts.reserve(mesh.vertices.size() * 3);
    for (const auto& v : mesh.vertices)
      for (int k = 0; k < 3; ++k) pts.push_back(double(v[k]) - com[k]);
    btConvexHullComputer hull;
    hull.compute(pts.data(), int(3 * sizeof(double)), int(mesh.vertices.size()), 0, 0);
    auto shape = std::make_unique<btConvexHullShape>();
    for (int i = 0; i < hull.vertices.size(); ++i) shape->addPoint(hull.vertices[i], false);
    shape->recalcLocalAabb();
    shape->setMargin(btScalar(margin));
    if (polyhedral) {
      // Separating-axis tests cost faces x edges: a 64-sided can's full hull (hundreds of faces)
      // made them most of the run time. The hull's support points in 150 directions spread over
      // the sphere keep the shape to well under a millimetre (flat bottoms stay flat, every face's
      // corner directions are among them) with far fewer vertices.
      std::vector<int> keep;
      const int n = 150;
      for (int k = 0; k < n; ++k) {
        const double z = 1.0 - 2.0 * (k + 0.5) / n, r = std::sqrt(std::max(0.0, 1.0 - z * z)), a = 2.399963229728653 * k;
        const btVector3 dir(btScalar(r * std::cos(a)), btScalar(r * std::sin(a)), btScalar(z));
        int best = 0;
        for (int i = 1; i < hull.vertices.size(); ++i)
          if (hull.vertices[i].dot(dir) > hull.vertices[best].dot(dir)) best = i;
        if (std::find(keep.begin(), keep.end(), best) == keep.end()) keep.push_back(best);
      }
      std::sort(keep.begin(), keep.end());
      auto small = std::make_unique<btConvexHullShape>();
      for (int i : keep) small->addPoint(hull.vertices[i], false);
      small->recalcLocalAabb();
      small->setMargin(btScalar(margin));
      small->initializePolyhedralFeatures();
      shape = std::move(small);
    }
    shapes.push_back(std::move(shape));
    return shapes.back().get();
  }

  btCollisionShape* mesh_shape(const Mesh& mesh, double margin) {
    coords.emplace_back();
    indices.emplace_back();
    auto& c = coords.back();
    auto& ix = indices.back();
    for (const auto& v : mesh.vertices)
      for (int k = 0; k < 3; ++k) c.push_back(btScalar(v[k]));
    for (const auto& t : mesh.triangles)
      for (int k = 0; k < 3; ++k) ix.push_back(int(t[k]));
    arrays.push_back(std::make_unique<btTriangleIndexVertexArray>(
        int(mesh.triangles.size()), ix.data(), int(3 * sizeof(int)), int(mesh.vertices.size()),
        c.data(), int(3 * sizeof(btScalar))));
    auto shape = std::make_unique<btBvhTriangleMeshShape>(arrays.back().get(), true);
    shape->setMargin(btScalar(margin));
    shapes.push_back(std::move(shape));
    return shapes.back().get();
  }
};

}  // namespace

SettleResult settle(const std::vector<PhysicsBody>& bodies, const PhysicsOptions& options) {
  auto w = std::make_unique<World>();
  w->world.setGravity(btVector3(0, 0, btScalar(-9.81)));
  w->world.getSolverInfo().m_numIterations = 30;
  if (options.polyhedral_contacts) {
    w->polyhedral = true;
    w->world.getDispatchInfo().m_enableSatConvex = true;
  }

  // The table: a slab whose top face is z = 0 (a box's margin lies inside its extents).
  const double slab = 0.025;
  w->shapes.push_back(std::make_unique<btBoxShape>(btVector3(
      btScalar(options.table_half_extents.x()), btScalar(options.table_half_extents.y()), btScalar(slab))));
  w->add_body(w->shapes.back().get(), 0, to_bt(Pose(Eigen::Translation3d(0, 0, -slab))), -1,
              options.friction);

  std::vector<btRigidBody*> rigid(bodies.size(), nullptr);
  std::vector<Eigen::Vector3d> com(bodies.size(), Eigen::Vector3d::Zero());
  for (size_t i = 0; i < bodies.size(); ++i) {
    const PhysicsBody& b = bodies[i];
    if (!b.model) fail(SRP_E_INVALID_ARG, "settle: bodies[" + std::to_string(i) + "] has no model");
    // Collision shapes from the first simplified level (<= ~1000 triangles): contact queries
    // against a 4000-triangle bowl cost seconds per settle. The FCL check on the full meshes
    // (contact_check.hpp) rejects any scene where the simplification let them interpenetrate.
    const Mesh& mesh = b.model->mesh_at_lod(!b.dynamic && b.model->support != Support::None ? 0 : 1);
    if (!b.dynamic && b.model->support != Support::None) {
      rigid[i] = w->add_body(w->mesh_shape(mesh, options.margin), 0, to_bt(b.table_from_object),
                             int(i), options.friction);
      continue;
    }
    com[i] = mesh_centroid(b.model->mesh);
    btCollisionShape* shape = w->hull_shape(mesh, com[i], options.margin);
    // Hollow or open meshes have little or no volume: fall back to the box volume.
    const double volume = std::max(mesh_volume(b.model->mesh), 0.3 * b.model->bbox.volume());
    const double mass = b.dynamic ? std::max(0.02, options.density * volume) : 0.0;
    const Pose body_pose = b.table_from_object * Eigen::Translation3d(com[i]);
    rigid[i] = w->add_body(shape, mass, to_bt(body_pose), int(i), options.friction);
    if (b.dynamic && b.upright_only) rigid[i]->setAngularFactor(btVector3(0, 0, 1));
  }

  SettleResult result;
  int quiet = 0;
  for (int step = 0; step < options.max_steps; ++step) {
    w->world.stepSimulation(btScalar(options.time_step), 0, btScalar(options.time_step));
    result.steps = step + 1;
    bool still = true;
    for (size_t i = 0; i < bodies.size() && still; ++i) {
      if (!bodies[i].dynamic) continue;
      still = rigid[i]->getLinearVelocity().length() < options.rest_linear &&
              rigid[i]->getAngularVelocity().length() < options.rest_angular;
    }
    quiet = still ? quiet + 1 : 0;
    if (quiet >= options.rest_steps) {
      result.at_rest = true;
      break;
    }
  }

  result.table_from_object.resize(bodies.size());
  for (size_t i = 0; i < bodies.size(); ++i) {
    const Pose body_pose = from_bt(rigid[i]->getWorldTransform());
    result.table_from_object[i] =
        bodies[i].dynamic || bodies[i].model->support == Support::None
            ? Pose(body_pose * Eigen::Translation3d(-com[i]))
            : bodies[i].table_from_object;
    if (!bodies[i].dynamic) result.table_from_object[i] = bodies[i].table_from_object;
  }

  // Resting contacts of the final state: manifold normals point from body 1 to body 0.
  w->world.performDiscreteCollisionDetection();
  const int n = w->dispatcher.getNumManifolds();
  std::vector<RestingContact> found;
  for (int m = 0; m < n; ++m) {
    const btPersistentManifold* manifold = w->dispatcher.getManifoldByIndexInternal(m);
    const int a = manifold->getBody0()->getUserIndex();
    const int b = manifold->getBody1()->getUserIndex();
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& pt = manifold->getContactPoint(p);
      if (pt.getDistance() > btScalar(4 * options.margin + 0.001)) continue;
      const double nz = double(pt.m_normalWorldOnB.z());  // points from B (body1) towards A (body0)
      int upper = -2, lower = -2;
      double weight = 0;
      if (nz > 0.3) upper = a, lower = b, weight = nz;
      else if (nz < -0.3) upper = b, lower = a, weight = -nz;
      if (upper < 0) continue;
      RestingContact* c = nullptr;
      for (auto& f : found)
        if (f.upper == upper && f.lower == lower) c = &f;
      if (!c) {
        found.push_back({upper, lower, 0, 0});
        c = &found.back();
      }
      c->points += 1;
      c->up_weight += weight;
    }
  }
  result.contacts = std::move(found);
  return result;
}

}  // namespace srp::sim
