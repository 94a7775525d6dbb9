package org.visitortracker.core.model;

/**
 * An axis-aligned box in pixel coordinates, origin top-left, as MOTChallenge writes it
 * ({@code bb_left, bb_top, bb_width, bb_height}). Boxes may extend past the image border.
 */
public record BoundingBox(double x, double y, double width, double height) {

    public BoundingBox {
        if (!(width >= 0) || !(height >= 0)) {
            throw new IllegalArgumentException("box width and height must be >= 0, got " + width + "x" + height);
        }
    }

    public static BoundingBox fromCorners(double x1, double y1, double x2, double y2) {
        return new BoundingBox(x1, y1, x2 - x1, y2 - y1);
    }

    /** Box of a given size whose bottom-centre (the feet of a standing person) is at (fx, fy). */
    public static BoundingBox fromFoot(double fx, double fy, double width, double height) {
        return new BoundingBox(fx - width / 2, fy - height, width, height);
    }

    public double right() { return x + width; }
    public double bottom() { return y + height; }
    public double centerX() { return x + width / 2; }
    public double centerY() { return y + height / 2; }
    /** Bottom-centre: where a standing person touches the ground. */
    public double footX() { return x + width / 2; }
    public double footY() { return y + height; }
    public double area() { return width * height; }
    public double aspect() { return height == 0 ? 0 : width / height; }

    public double intersection(BoundingBox o) {
        double iw = Math.min(right(), o.right()) - Math.max(x, o.x);
        double ih = Math.min(bottom(), o.bottom()) - Math.max(y, o.y);
        return (iw <= 0 || ih <= 0) ? 0 : iw * ih;
    }

    /** Intersection over union; 0 for two empty boxes. */
    public double iou(BoundingBox o) {
        double inter = intersection(o);
        double union = area() + o.area() - inter;
        return union <= 0 ? 0 : inter / union;
    }

    public BoundingBox translate(double dx, double dy) {
        return new BoundingBox(x + dx, y + dy, width, height);
    }

    public BoundingBox clip(int imageWidth, int imageHeight) {
        double x1 = Math.max(0, x), y1 = Math.max(0, y);
        double x2 = Math.min(imageWidth, right()), y2 = Math.min(imageHeight, bottom());
        return fromCorners(x1, y1, Math.max(x1, x2), Math.max(y1, y2));
    }
}
