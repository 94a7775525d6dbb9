package org.visitortracker.core.track;

/**
 * A lost visitor found again.
 *
 * @param visitorId      the lost visitor
 * @param detectionIndex index of the detection in the frame's detection list ({@link AssociationStep#detections()})
 * @param cost           the search's matching cost (lower is better)
 */
public record Recovery(int visitorId, int detectionIndex, double cost) {
}
