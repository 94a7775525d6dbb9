package org.visitortracker.core.model;

/** A predicted image foot point of a visitor {@code horizon} frames after {@code frame}. */
public record Prediction(int visitorId, int frame, int horizon, double x, double y) {
}
