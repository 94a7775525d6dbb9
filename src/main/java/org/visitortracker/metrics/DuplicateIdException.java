package org.visitortracker.metrics;

/**
 * The same id appears twice in one frame of the ground truth or of the results. TrackEval refuses such input
 * ("Tracker predicts the same ID more than once in a single timestep"), and so do we: py-motmetrics would
 * silently count both boxes, which makes HOTA undefined and CLEAR MOT disagree between the tools.
 * The indices are positions in the row list given to {@link MotEvaluator#evaluate}.
 */
public class DuplicateIdException extends IllegalArgumentException {
    private final boolean groundTruth;
    private final int frame;
    private final int id;
    private final int firstIndex;
    private final int secondIndex;

    public DuplicateIdException(boolean groundTruth, int frame, int id, int firstIndex, int secondIndex) {
        super((groundTruth ? "ground truth" : "results") + " has id " + id + " twice in frame " + frame
                + " (rows " + (firstIndex + 1) + " and " + (secondIndex + 1) + ")");
        this.groundTruth = groundTruth;
        this.frame = frame;
        this.id = id;
        this.firstIndex = firstIndex;
        this.secondIndex = secondIndex;
    }

    public boolean groundTruth() { return groundTruth; }
    public int frame() { return frame; }
    public int id() { return id; }
    public int firstIndex() { return firstIndex; }
    public int secondIndex() { return secondIndex; }
}
