package org.visitortracker.core.analysis;

/**
 * Distance from the camera to a visitor (the paper's depth agent), in metres.
 * <p>
 * Two models, chosen by configuration:
 * <ul>
 *   <li>Ground plane: with an image-to-ground homography and the camera's ground position
 *   (the point under the camera, in the same metric frame), depth is the Euclidean distance from the
 *   camera, sqrt(d^2 + h^2), with d the ground distance to the visitor's foot and h the camera height.</li>
 *   <li>Pinhole with tilt (no homography): a camera at height h, tilted down by theta, focal length f
 *   pixels, principal row cy. The ray through image row v meets the ground at ground distance
 *   d = h / tan(theta + atan((v - cy) / f)); depth = sqrt(d^2 + h^2). Rows at or above the horizon give
 *   +infinity.</li>
 * </ul>
 * Both use the foot point (bottom-centre of the box), which is on the ground for a standing person.
 */
public final class DepthEstimator {
    private final double cameraHeight;
    private final double tiltRadians;
    private final double focalPixels;
    private final double principalRow;
    private final double cameraGroundX;
    private final double cameraGroundY;

    public DepthEstimator(double cameraHeight, double tiltDegrees, double focalPixels, double principalRow,
                          double cameraGroundX, double cameraGroundY) {
        this.cameraHeight = cameraHeight;
        this.tiltRadians = Math.toRadians(tiltDegrees);
        this.focalPixels = focalPixels;
        this.principalRow = principalRow;
        this.cameraGroundX = cameraGroundX;
        this.cameraGroundY = cameraGroundY;
    }

    public boolean usesGroundPlane() {
        return !Double.isNaN(cameraGroundX) && !Double.isNaN(cameraGroundY);
    }

    public double depth(GroundPoint p) {
        if (usesGroundPlane() && p.hasGround()) {
            double d = Math.hypot(p.groundX() - cameraGroundX, p.groundY() - cameraGroundY);
            return Math.hypot(d, cameraHeight);
        }
        double angle = tiltRadians + Math.atan((p.imageY() - principalRow) / focalPixels);
        if (angle <= 0) return Double.POSITIVE_INFINITY;
        double d = cameraHeight / Math.tan(angle);
        return Math.hypot(d, cameraHeight);
    }
}
