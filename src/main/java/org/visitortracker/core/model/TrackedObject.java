package org.visitortracker.core.model;

/**
 * A box with an identity in one frame: what a tracker outputs and a MOT results line holds.
 *
 * @param frame     1-based frame number
 * @param visitorId the visitor (track) id, >= 1
 * @param box       box in pixels
 * @param confidence score written to the results file
 */
public record TrackedObject(int frame, int visitorId, BoundingBox box, double confidence) {
}
