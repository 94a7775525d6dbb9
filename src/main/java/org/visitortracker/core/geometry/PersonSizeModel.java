package org.visitortracker.core.geometry;

import org.visitortracker.core.model.BoundingBox;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Expected image size of a standing person whose feet are at an image point, from the ground-plane
 * homography. For a pinhole camera an upright object at distance Z is imaged f*H/Z tall and a ground
 * segment of length W across the line of sight f*W/Z wide, so the person's box is
 * (W, H) times the local pixels-per-metre of the ground measured along the image's horizontal
 * direction. {@code heightMetres} and {@code widthMetres} are therefore "effective" sizes: a person's
 * height times the foreshortening of a tilted camera, and the width of the annotated box. They are
 * either given (a site operator: ~1.7 m and ~0.6 m for a near-horizontal camera) or fitted as medians
 * from boxes whose foot points are known ({@link #fit}).
 */
public record PersonSizeModel(Homography homography, double heightMetres, double widthMetres) {

    public PersonSizeModel {
        if (homography == null) throw new IllegalArgumentException("homography is required");
        if (!(heightMetres > 0 && heightMetres < 10)) throw new IllegalArgumentException("person height must be in (0, 10) m, got " + heightMetres);
        if (!(widthMetres > 0 && widthMetres < 5)) throw new IllegalArgumentException("person width must be in (0, 5) m, got " + widthMetres);
    }

    /** Pixels per ground metre at the image point, or NaN above the horizon / outside the model. */
    public double pixelsPerMetre(double footX, double footY) {
        double mpp = homography.metresPerPixelHorizontal(footX, footY);
        return mpp > 0 && Double.isFinite(mpp) ? 1.0 / mpp : Double.NaN;
    }

    public double expectedHeight(double footX, double footY) {
        return heightMetres * pixelsPerMetre(footX, footY);
    }

    public double expectedWidth(double footX, double footY) {
        return widthMetres * pixelsPerMetre(footX, footY);
    }

    /** The box a standing person with feet at (footX, footY) is expected to have. */
    public BoundingBox expectedBox(double footX, double footY) {
        return BoundingBox.fromFoot(footX, footY, expectedWidth(footX, footY), expectedHeight(footX, footY));
    }

    /** Fits the effective height and width as medians over sample boxes (robust to a few bad boxes). */
    public static PersonSizeModel fit(Homography h, List<BoundingBox> boxes) {
        if (boxes.isEmpty()) throw new IllegalArgumentException("no boxes to fit a person size from");
        List<Double> hs = new ArrayList<>(), ws = new ArrayList<>();
        for (BoundingBox b : boxes) {
            double mpp = h.metresPerPixelHorizontal(b.footX(), b.footY());
            if (!(mpp > 0) || !Double.isFinite(mpp)) continue;
            hs.add(b.height() * mpp);
            ws.add(b.width() * mpp);
        }
        if (hs.isEmpty()) throw new IllegalArgumentException("no box has its foot point on the ground plane");
        return new PersonSizeModel(h, median(hs), median(ws));
    }

    static double median(List<Double> v) {
        double[] a = v.stream().mapToDouble(Double::doubleValue).toArray();
        Arrays.sort(a);
        int n = a.length;
        return n % 2 == 1 ? a[n / 2] : (a[n / 2 - 1] + a[n / 2]) / 2;
    }
}
