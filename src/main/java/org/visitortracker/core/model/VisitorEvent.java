package org.visitortracker.core.model;

/** Something that happened to a visitor at a frame; {@code detail} is free text for operators. */
public record VisitorEvent(EventType type, int visitorId, int frame, double value, String detail) {

    /**
     * A visitor leaves: {@code value} = visitors present after; {@code mergedInto} = the visitor this id turned
     * out to be (a young track taken over), or null when it was a person of its own.
     */
    public static VisitorEvent departure(int visitorId, int frame, int present, Integer mergedInto) {
        return new VisitorEvent(EventType.DEPARTURE, visitorId, frame, present,
                mergedInto == null ? "departed" : "merged into visitor " + mergedInto);
    }
}
