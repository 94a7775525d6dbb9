package org.visitortracker.core.track;

import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The state every {@link LostVisitorSearch} keeps: the lost visitors, in the order they were lost
 * (iteration order matters for deterministic tie-breaking in the searches).
 */
abstract class LostVisitorStore implements LostVisitorSearch {
    protected final Map<Integer, LostVisitor> lost = new LinkedHashMap<>();

    @Override
    public void onLost(LostVisitor visitor) {
        lost.put(visitor.id(), visitor);
    }

    @Override
    public void forget(int visitorId) {
        lost.remove(visitorId);
    }

    @Override
    public Collection<Integer> lostIds() {
        return List.copyOf(lost.keySet());
    }
}
