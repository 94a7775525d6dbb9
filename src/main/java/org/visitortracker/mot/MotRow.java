package org.visitortracker.mot;

import org.visitortracker.core.model.BoundingBox;

/**
 * One line of a MOTChallenge text file: {@code frame, id, bb_left, bb_top, bb_width, bb_height, conf, x, y, z}.
 * In gt.txt {@code conf} 0 marks a box to ignore; in det.txt {@code id} is -1 and conf is the score.
 */
public record MotRow(int frame, int id, BoundingBox box, double conf, double x, double y, double z) {
}
