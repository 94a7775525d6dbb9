package org.visitortracker.core.model;

/** Something that happened to a visitor at a frame; {@code detail} is free text for operators. */
public record VisitorEvent(EventType type, int visitorId, int frame, double value, String detail) {
}
