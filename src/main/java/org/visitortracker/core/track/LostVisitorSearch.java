package org.visitortracker.core.track;

import java.util.Collection;
import java.util.List;

/**
 * Re-identification of lost visitors among the detections that no active track took. Holds its own
 * state (the lost visitors) so that it can live in a separate agent and talk to the tracker by
 * messages: the tracker sends {@link #onLost} snapshots and {@link #forget} on departure, the
 * search answers {@link #search} with recoveries.
 */
public interface LostVisitorSearch {

    void onLost(LostVisitor visitor);

    /**
     * Matches lost visitors to unmatched detections of {@code frame}, one to one. A returned visitor
     * counts as given back and is removed from this search's state.
     */
    List<Recovery> search(int frame, List<AssociationStep.UnmatchedDetection> unmatched);

    /** Drop a visitor (departed, or recovered elsewhere). Unknown ids are ignored. */
    void forget(int visitorId);

    /** Ids currently searched for. */
    Collection<Integer> lostIds();
}
