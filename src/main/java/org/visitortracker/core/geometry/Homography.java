package org.visitortracker.core.geometry;

import org.ejml.simple.SimpleMatrix;
import org.ejml.simple.SimpleSVD;

import java.util.List;
import java.util.Locale;

/**
 * A plane-to-plane projective map between image pixels and ground-plane coordinates (metres).
 * {@link #toGround} maps an image point (a person's foot) onto the ground; {@link #toImage} is the inverse.
 * Fitted by the normalised Direct Linear Transform (Hartley &amp; Zisserman, "Multiple View Geometry",
 * 2nd ed., algorithm 4.2): both point sets are translated and scaled to mean distance sqrt(2) from the
 * origin before the SVD, which keeps the fit well conditioned with pixel and metre magnitudes mixed.
 */
public final class Homography {
    private final SimpleMatrix h;     // image -> ground
    private final SimpleMatrix hInv;  // ground -> image

    public Homography(double[] rowMajor9) {
        if (rowMajor9.length != 9) throw new IllegalArgumentException("a homography needs 9 values, got " + rowMajor9.length);
        SimpleMatrix m = new SimpleMatrix(3, 3, true, rowMajor9);
        double det = m.determinant();
        if (!(Math.abs(det) > 1e-15) || !Double.isFinite(det)) {
            throw new IllegalArgumentException("homography is singular (det " + det + ")");
        }
        double s = m.get(2, 2) != 0 ? m.get(2, 2) : 1;
        this.h = m.divide(s);
        this.hInv = h.invert();
    }

    /** Least-squares DLT fit from at least 4 image/ground correspondences (no 3 collinear). */
    public static Homography fit(List<Point2> image, List<Point2> ground) {
        int n = image.size();
        if (n != ground.size()) throw new IllegalArgumentException("point lists differ in size: " + n + " vs " + ground.size());
        if (n < 4) throw new IllegalArgumentException("a homography needs at least 4 point pairs, got " + n);
        SimpleMatrix ti = normaliser(image), tg = normaliser(ground);
        // at least 9 rows (a zero row for exactly 4 points) so that the SVD's V holds the null vector
        SimpleMatrix a = new SimpleMatrix(Math.max(9, 2 * n), 9);
        for (int i = 0; i < n; i++) {
            double[] p = apply(ti, image.get(i).x(), image.get(i).y());
            double[] q = apply(tg, ground.get(i).x(), ground.get(i).y());
            double x = p[0], y = p[1], u = q[0], v = q[1];
            // q ~ H p:  rows of the cross product q x (H p) = 0
            a.setRow(2 * i, 0, -x, -y, -1, 0, 0, 0, u * x, u * y, u);
            a.setRow(2 * i + 1, 0, 0, 0, 0, -x, -y, -1, v * x, v * y, v);
        }
        SimpleSVD<SimpleMatrix> svd = a.svd();
        SimpleMatrix v = svd.getV();
        // the right singular vector of the smallest singular value
        double[] w = svd.getSingularValues();
        int min = 0;
        for (int i = 1; i < w.length; i++) if (w[i] < w[min]) min = i;
        SimpleMatrix hn = new SimpleMatrix(3, 3);
        for (int i = 0; i < 9; i++) hn.set(i / 3, i % 3, v.get(i, min));
        if (w.length > 1) {
            double second = Double.MAX_VALUE, max = 0;
            for (int i = 0; i < w.length; i++) {
                if (i != min) second = Math.min(second, w[i]);
                max = Math.max(max, w[i]);
            }
            if (second < 1e-9 * max) throw new IllegalArgumentException("degenerate point configuration (collinear points?)");
        }
        SimpleMatrix full = tg.invert().mult(hn).mult(ti);
        double[] vals = new double[9];
        for (int i = 0; i < 9; i++) vals[i] = full.get(i / 3, i % 3);
        return new Homography(vals);
    }

    private static SimpleMatrix normaliser(List<Point2> pts) {
        double mx = 0, my = 0;
        for (Point2 p : pts) { mx += p.x(); my += p.y(); }
        mx /= pts.size(); my /= pts.size();
        double d = 0;
        for (Point2 p : pts) d += Math.hypot(p.x() - mx, p.y() - my);
        d /= pts.size();
        double s = d > 0 ? Math.sqrt(2) / d : 1;
        return new SimpleMatrix(3, 3, true, new double[]{s, 0, -s * mx, 0, s, -s * my, 0, 0, 1});
    }

    private static double[] apply(SimpleMatrix m, double x, double y) {
        double w = m.get(2, 0) * x + m.get(2, 1) * y + m.get(2, 2);
        return new double[]{(m.get(0, 0) * x + m.get(0, 1) * y + m.get(0, 2)) / w,
                (m.get(1, 0) * x + m.get(1, 1) * y + m.get(1, 2)) / w};
    }

    /** Image pixel to ground metres. */
    public Point2 toGround(double u, double v) {
        double[] r = apply(h, u, v);
        return new Point2(r[0], r[1]);
    }

    public Point2 toGround(Point2 image) {
        return toGround(image.x(), image.y());
    }

    /** Ground metres to image pixel. */
    public Point2 toImage(double x, double y) {
        double[] r = apply(hInv, x, y);
        return new Point2(r[0], r[1]);
    }

    public Point2 toImage(Point2 ground) {
        return toImage(ground.x(), ground.y());
    }

    /**
     * Metres on the ground per image pixel along the image's horizontal direction at (u, v): the local
     * scale that makes distant people small. Computed by central difference of {@link #toGround}.
     */
    public double metresPerPixelHorizontal(double u, double v) {
        return toGround(u + 0.5, v).distance(toGround(u - 0.5, v));
    }

    /** Root-mean-square ground distance (metres) between mapped image points and their ground points. */
    public double rmsGroundError(List<Point2> image, List<Point2> ground) {
        double s = 0;
        for (int i = 0; i < image.size(); i++) {
            double d = toGround(image.get(i)).distance(ground.get(i));
            s += d * d;
        }
        return Math.sqrt(s / image.size());
    }

    /** Row-major image-to-ground matrix, scaled so that h33 = 1. */
    public double[] matrix() {
        double[] out = new double[9];
        for (int i = 0; i < 9; i++) out[i] = h.get(i / 3, i % 3);
        return out;
    }

    public String format() {
        double[] m = matrix();
        StringBuilder sb = new StringBuilder();
        for (int i = 0; i < 9; i++) {
            if (i > 0) sb.append(", ");
            sb.append(String.format(Locale.ROOT, "%.10g", m[i]));
        }
        return sb.toString();
    }
}
