#include "world/contacts.hpp"

namespace singletrack {

bool touches_static(const btDiscreteDynamicsWorld& world, const btCollisionObject* body,
                    double max_gap) {
  const btDispatcher* dispatcher = world.getDispatcher();
  const int n = dispatcher->getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* m =
        const_cast<btDispatcher*>(dispatcher)->getManifoldByIndexInternal(i);
    const btCollisionObject* a = m->getBody0();
    const btCollisionObject* b = m->getBody1();
    const btCollisionObject* other = a == body ? b : (b == body ? a : nullptr);
    if (!other || !other->isStaticObject()) continue;
    for (int k = 0; k < m->getNumContacts(); ++k)
      if (m->getContactPoint(k).getDistance() <= max_gap) return true;
  }
  return false;
}

}  // namespace singletrack
