package org.visitortracker.core.model;

/**
 * One object seen in one frame, before any identity is given to it.
 *
 * @param frame      frame number, 1-based as in MOTChallenge
 * @param box        the object's box in pixels
 * @param confidence detector score (MOG2 blobs use 1; det.txt keeps its score)
 */
public record Detection(int frame, BoundingBox box, double confidence) {
}
