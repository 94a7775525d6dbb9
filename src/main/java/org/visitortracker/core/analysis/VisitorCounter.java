package org.visitortracker.core.analysis;

import java.util.Collection;
import java.util.Set;
import java.util.TreeSet;

/**
 * Visitors present now, arrivals and departures (the paper's count agent). A visitor is present
 * from the frame they are registered until they depart; a lost (coasting) visitor still counts,
 * because they are most often hidden behind a column, not gone.
 */
public final class VisitorCounter {
    private final Set<Integer> present = new TreeSet<>();
    private int arrivals;
    private int departures;
    private int maxPresent;
    private int frameOfMax;

    public record Count(int frame, int present, int arrivals, int departures, int maxPresent) {}

    public Count update(int frame, Collection<Integer> arrived, Collection<Integer> departed) {
        for (int id : arrived) {
            if (present.add(id)) arrivals++;
        }
        for (int id : departed) {
            if (present.remove(id)) departures++;
        }
        if (present.size() > maxPresent) {
            maxPresent = present.size();
            frameOfMax = frame;
        }
        return new Count(frame, present.size(), arrivals, departures, maxPresent);
    }

    public int present() { return present.size(); }
    public int arrivals() { return arrivals; }
    public int departures() { return departures; }
    public int maxPresent() { return maxPresent; }
    public int frameOfMax() { return frameOfMax; }
    public Set<Integer> presentIds() { return Set.copyOf(present); }
}
