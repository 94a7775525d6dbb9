package org.visitortracker.core.model;

/**
 * One point of a visitor's path: image foot point, ground position (metres, NaN without a
 * ground model), and the kinematics derived there.
 */
public record PathPoint(int visitorId, int frame, double imageX, double imageY,
                        double groundX, double groundY, double speed, double direction, double depth) {
}
