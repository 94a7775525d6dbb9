package org.visitortracker.core.detect;

import org.visitortracker.cv.OpenCv;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.imgproc.Imgproc;
import org.visitortracker.core.geometry.PersonSizeModel;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.Detection;

import java.util.ArrayList;
import java.util.List;

/**
 * Foreground blobs turned into people with the ground-plane size prior ({@link PersonSizeModel}): the
 * expected box of a person standing at a blob's foot point tells
 * <ul>
 *   <li>fragments of one body (cut by the lamp post, or by clothes the colour of the pavement) apart from
 *       separate people: fragments whose union still fits one expected box are merged;</li>
 *   <li>noise from people: blobs much shorter than a person at their foot point are dropped;</li>
 *   <li>groups from individuals: a blob k expected widths wide is split into k people at the minima of its
 *       column projection (the gaps between bodies); a blob much taller than expected is one person behind
 *       another, the far one's feet higher in the image;</li>
 *   <li>the box itself: a box of the expected size at the foot point (when {@code snap} is 1) is steadier than
 *       the segmented extent, which loses heads and feet of the colour of the background.</li>
 * </ul>
 * The confidence of a box is the fraction of its pixels that are foreground.
 */
public final class GroundPlaneBlobDetector {
    static {
        OpenCv.load(); // before any Mat field is created
    }

    private final DetectorConfig cfg;
    private final PersonSizeModel size;
    private final Mat labels = new Mat(), stats = new Mat(), centroids = new Mat();
    private byte[] pixels = new byte[0];
    private int cols, rows;

    /** A merged foreground region, before it is cut into people. */
    public record Blob(int x0, int y0, int x1, int y1) {
        BoundingBox box() { return new BoundingBox(x0, y0, x1 - x0, y1 - y0); }
        Blob union(Blob o) { return new Blob(Math.min(x0, o.x0), Math.min(y0, o.y0), Math.max(x1, o.x1), Math.max(y1, o.y1)); }
    }

    public GroundPlaneBlobDetector(DetectorConfig cfg, PersonSizeModel size) {
        this.cfg = cfg;
        this.size = size;
    }

    /** Regions of motion after merging fragments, for the HOG stage. Call {@link #detect} first. */
    private List<Blob> lastBlobs = List.of();

    public List<Blob> lastBlobs() {
        return lastBlobs;
    }

    public List<Detection> detect(int frame, Mat mask) {
        cols = mask.cols();
        rows = mask.rows();
        if (pixels.length != cols * rows) pixels = new byte[cols * rows];
        mask.get(0, 0, pixels);
        int n = Imgproc.connectedComponentsWithStats(mask, labels, stats, centroids, 8, CvType.CV_32S);
        List<Blob> blobs = new ArrayList<>();
        int[] s = new int[5];
        for (int i = 1; i < n; i++) {
            stats.get(i, 0, s);
            if (s[4] < 8) continue; // a few stray pixels cannot be part of anyone
            blobs.add(new Blob(s[0], s[1], s[0] + s[2], s[1] + s[3]));
        }
        blobs = mergeFragments(blobs);
        List<Blob> kept = new ArrayList<>();
        List<Detection> out = new ArrayList<>();
        for (Blob b : blobs) {
            double fx = (b.x0 + b.x1) / 2.0;
            double we = size.expectedWidth(fx, b.y1), he = size.expectedHeight(fx, b.y1);
            if (!(we > 1 && he > 1)) continue;
            if ((b.y1 - b.y0) < cfg.minHeightRatio() * he) continue;
            kept.add(b);
            for (Blob part : splitColumns(b, we)) {
                for (BoundingBox box : peopleIn(part)) {
                    out.add(new Detection(frame, box, fill(box)));
                }
            }
        }
        lastBlobs = kept;
        return out;
    }

    List<Blob> mergeFragments(List<Blob> in) {
        List<Blob> blobs = new ArrayList<>(in);
        boolean merged = true;
        while (merged) {
            merged = false;
            outer:
            for (int i = 0; i < blobs.size(); i++) {
                for (int j = i + 1; j < blobs.size(); j++) {
                    Blob u = blobs.get(i).union(blobs.get(j));
                    double fx = (u.x0 + u.x1) / 2.0;
                    double we = size.expectedWidth(fx, u.y1), he = size.expectedHeight(fx, u.y1);
                    if (we > 1 && he > 1 && (u.x1 - u.x0) <= cfg.mergeSlack() * we && (u.y1 - u.y0) <= cfg.mergeSlack() * he) {
                        blobs.set(i, u);
                        blobs.remove(j);
                        merged = true;
                        break outer;
                    }
                }
            }
        }
        return blobs;
    }

    /**
     * Cuts a blob into people. Heads first, as in W4 (I. Haritaoglu, D. Harwood, L. Davis, "W4: real-time
     * surveillance of people and their activities", PAMI 2000): peaks of the silhouette's upper contour at
     * least half a person apart, each standing out by {@code headProminence} of a person's height, are
     * separate heads, and the blob is cut at the lowest point of the upper contour between two heads. A blob
     * too wide for its heads (people of equal height side by side, heads merged) is cut into k equal parts,
     * each cut moved to the deepest gap of the column projection near it.
     */
    List<Blob> splitColumns(Blob b, double expectedWidth) {
        int w = b.x1 - b.x0;
        if (w < 2) return List.of(tighten(b));
        int[] proj = new int[w];
        int[] up = new int[w];
        for (int x = 0; x < w; x++) up[x] = 0;
        for (int y = b.y0; y < b.y1; y++) {
            int row = y * cols;
            for (int x = b.x0; x < b.x1; x++) {
                if (pixels[row + x] != 0) {
                    int i = x - b.x0;
                    if (proj[i] == 0) up[i] = b.y1 - y; // height above the blob's bottom of the first pixel from the top
                    proj[i]++;
                }
            }
        }
        int r = Math.max(1, (int) (expectedWidth / 8));
        double[] sm = smooth(proj, r), hp = smooth(up, r);
        double fx = (b.x0 + b.x1) / 2.0;
        double he = size.expectedHeight(fx, b.y1);
        List<Integer> heads = heads(hp, expectedWidth, cfg.headProminence() * he);
        List<Integer> cuts = new ArrayList<>();
        cuts.add(0);
        double ratio = w / expectedWidth;
        int k = ratio > cfg.splitWidthRatio() ? Math.max(2, (int) Math.round(ratio)) : 1;
        if (heads.size() >= 2 && heads.size() >= k) {
            for (int i = 0; i + 1 < heads.size(); i++) {
                int best = heads.get(i) + 1;
                for (int x = heads.get(i) + 1; x < heads.get(i + 1); x++) if (hp[x] < hp[best]) best = x;
                cuts.add(best);
            }
        } else if (k >= 2) {
            double step = w / (double) k;
            for (int c = 1; c < k; c++) {
                int nominal = (int) Math.round(c * step);
                int lo = Math.max(cuts.get(cuts.size() - 1) + 1, (int) Math.round(nominal - 0.35 * step));
                int hi = Math.min(w - 1, (int) Math.round(nominal + 0.35 * step));
                int best = Math.min(Math.max(nominal, lo), w - 1);
                for (int i = lo; i <= hi; i++) if (sm[i] < sm[best]) best = i;
                cuts.add(best);
            }
        } else {
            return List.of(tighten(b));
        }
        cuts.add(w);
        List<Blob> parts = new ArrayList<>();
        for (int c = 0; c + 1 < cuts.size(); c++) {
            if (cuts.get(c + 1) <= cuts.get(c)) continue;
            Blob p = tighten(new Blob(b.x0 + cuts.get(c), b.y0, b.x0 + cuts.get(c + 1), b.y1));
            if (p != null) parts.add(p);
        }
        return parts;
    }

    private static double[] smooth(int[] v, int r) {
        int n = v.length;
        double[] out = new double[n];
        for (int i = 0; i < n; i++) {
            double acc = 0;
            int c = 0;
            for (int j = Math.max(0, i - r); j <= Math.min(n - 1, i + r); j++) { acc += v[j]; c++; }
            out[i] = acc / c;
        }
        return out;
    }

    /** Columns of head peaks: local maxima at least half a person apart, each prominent by minProminence. */
    static List<Integer> heads(double[] hp, double expectedWidth, double minProminence) {
        int n = hp.length;
        int half = Math.max(1, (int) (expectedWidth / 2));
        List<Integer> peaks = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            boolean max = true;
            for (int j = Math.max(0, i - half); j <= Math.min(n - 1, i + half) && max; j++) {
                if (hp[j] > hp[i] || (hp[j] == hp[i] && j < i)) max = false;
            }
            if (max) peaks.add(i);
        }
        // keep a peak only if the contour dips by minProminence between it and each kept neighbour
        List<Integer> kept = new ArrayList<>();
        for (int p : peaks) {
            if (kept.isEmpty()) { kept.add(p); continue; }
            int q = kept.get(kept.size() - 1);
            double dip = Double.MAX_VALUE;
            for (int x = q; x <= p; x++) dip = Math.min(dip, hp[x]);
            if (Math.min(hp[p], hp[q]) - dip >= minProminence) {
                kept.add(p);
            } else if (hp[p] > hp[q]) {
                kept.set(kept.size() - 1, p);
            }
        }
        return kept;
    }

    /** Shrinks a region to the rows and columns that hold foreground; null if none. */
    private Blob tighten(Blob b) {
        int minX = Integer.MAX_VALUE, maxX = -1, minY = Integer.MAX_VALUE, maxY = -1;
        for (int y = b.y0; y < b.y1; y++) {
            int row = y * cols;
            for (int x = b.x0; x < b.x1; x++) {
                if (pixels[row + x] != 0) {
                    if (x < minX) minX = x;
                    if (x > maxX) maxX = x;
                    if (y < minY) minY = y;
                    if (y > maxY) maxY = y;
                }
            }
        }
        return maxX < 0 ? null : new Blob(minX, minY, maxX + 1, maxY + 1);
    }

    /** One box, or two when the region is as tall as two people one behind the other. */
    private List<BoundingBox> peopleIn(Blob p) {
        if (p == null) return List.of();
        double fx = (p.x0 + p.x1) / 2.0;
        double he = size.expectedHeight(fx, p.y1);
        if (!(he > 1)) return List.of();
        List<BoundingBox> out = new ArrayList<>();
        double footY = p.y1;
        if (p.y1 >= rows - 1) {
            // feet below the image: the head is the reliable end, the foot is where a person of expected height ends
            footY = footFromTop(fx, p.y0, p.y1);
        }
        double we = size.expectedWidth(fx, footY);
        // cut by the left or right border: the inner edge is the reliable one
        if (p.x0 <= 0 && p.x1 - p.x0 < we) fx = p.x1 - we / 2;
        else if (p.x1 >= cols - 1 && p.x1 - p.x0 < we) fx = p.x0 + we / 2;
        out.add(snapped(fx, footY, p.x1 - p.x0, footY - p.y0));
        if (p.y1 - p.y0 > cfg.stackHeightRatio() * he) {
            // the far person's head is the region's top
            double y = footFromTop(fx, p.y0, p.y1);
            if (y < p.y1 - 0.5 * he) out.add(snapped(fx, y, p.x1 - p.x0, y - p.y0));
        }
        return out;
    }

    /** The foot row y of a person whose head is at row top: y - expectedHeight(y) = top (fixed point). */
    private double footFromTop(double fx, double top, double fallback) {
        double y = fallback;
        for (int it = 0; it < 10; it++) {
            double h = size.expectedHeight(fx, y);
            if (!(h > 1)) return fallback;
            y = top + h;
        }
        return y;
    }

    private BoundingBox snapped(double fx, double fy, double measuredW, double measuredH) {
        double we = size.expectedWidth(fx, fy), he = size.expectedHeight(fx, fy);
        double a = cfg.snap();
        double w = a * we + (1 - a) * Math.min(measuredW, we * cfg.splitWidthRatio());
        double h = a * he + (1 - a) * Math.min(measuredH, he * cfg.stackHeightRatio());
        return BoundingBox.fromFoot(fx, fy, w, h);
    }

    /** Fraction of foreground pixels inside a box (clipped to the image). */
    double fill(BoundingBox b) {
        BoundingBox c = b.clip(cols, rows);
        int x0 = (int) c.x(), y0 = (int) c.y(), x1 = (int) Math.ceil(c.right()), y1 = (int) Math.ceil(c.bottom());
        long on = 0, all = 0;
        for (int y = y0; y < Math.min(y1, rows); y++) {
            int row = y * cols;
            for (int x = x0; x < Math.min(x1, cols); x++) {
                all++;
                if (pixels[row + x] != 0) on++;
            }
        }
        return all == 0 ? 0 : on / (double) all;
    }
}
