package org.visitortracker.pipeline;

/**
 * One video frame as plain bytes (BGR, 8 bits a channel, row-major) with its foreground mask (one
 * byte a pixel, 255 = moving), so it can travel in an ACL message between containers.
 * {@code bgr} and {@code mask} are null when tracking runs on detections alone (no pixels).
 */
public record FrameData(int frame, int width, int height, byte[] bgr, byte[] mask, double motionFraction) {

    public boolean hasPixels() {
        return bgr != null;
    }

    public static FrameData withoutPixels(int frame, int width, int height) {
        return new FrameData(frame, width, height, null, null, 0);
    }
}
