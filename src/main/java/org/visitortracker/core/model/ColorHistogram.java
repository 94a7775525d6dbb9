package org.visitortracker.core.model;

import java.util.Arrays;

/**
 * A colour histogram of one object, flattened bins (for HSV: hue-major, then saturation).
 * Comparison is OpenCV's {@code HISTCMP_CORREL}, the paper's eq. (1):
 * d(H1,H2) = sum((H1-m1)(H2-m2)) / sqrt(sum((H1-m1)^2) sum((H2-m2)^2)), in [-1, 1], 1 = identical.
 * Computed here in plain Java so the core needs no native library; a test checks it
 * against {@code Imgproc.compareHist}.
 */
public record ColorHistogram(float[] bins) {

    public ColorHistogram {
        bins = bins.clone();
    }

    @Override
    public float[] bins() {
        return bins.clone();
    }

    public int size() {
        return bins.length;
    }

    public float bin(int i) {
        return bins[i];
    }

    /** OpenCV's HISTCMP_CORREL. Returns 1 when both are constant and equal, 0 when only one is constant. */
    public double correlation(ColorHistogram other) {
        float[] a = bins, b = other.bins;
        if (a.length != b.length) {
            throw new IllegalArgumentException("histograms differ in size: " + a.length + " vs " + b.length);
        }
        int n = a.length;
        double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
        for (int i = 0; i < n; i++) {
            double x = a[i], y = b[i];
            sa += x; sb += y; saa += x * x; sbb += y * y; sab += x * y;
        }
        double scale = 1.0 / n;
        double num = sab - sa * sb * scale;
        double denom2 = (saa - sa * sa * scale) * (sbb - sb * sb * scale);
        // OpenCV: abs(denom2) > DBL_EPSILON ? num/sqrt(denom2) : 1.
        return Math.abs(denom2) > 2.220446049250313e-16 ? num / Math.sqrt(denom2) : 1.0;
    }

    /**
     * Bhattacharyya coefficient sum(sqrt(H1 H2)) / sqrt(sum H1 sum H2), in [0, 1], 1 = identical
     * (Bhattacharyya 1943). OpenCV's HISTCMP_BHATTACHARYYA is the distance sqrt(1 - this). For a
     * histogram of several parts, each summing to the same share, it is the mean of the parts' coefficients.
     * Returns 0 when either histogram is empty.
     */
    public double bhattacharyya(ColorHistogram other) {
        float[] a = bins, b = other.bins;
        if (a.length != b.length) {
            throw new IllegalArgumentException("histograms differ in size: " + a.length + " vs " + b.length);
        }
        double sa = 0, sb = 0, s = 0;
        for (int i = 0; i < a.length; i++) {
            sa += a[i]; sb += b[i];
            s += Math.sqrt((double) a[i] * b[i]);
        }
        return sa > 0 && sb > 0 ? Math.min(1.0, s / Math.sqrt(sa * sb)) : 0;
    }

    /** Exponential blend used to keep a visitor's model current: (1-alpha)*this + alpha*other. */
    public ColorHistogram blend(ColorHistogram other, double alpha) {
        float[] out = new float[bins.length];
        for (int i = 0; i < out.length; i++) {
            out[i] = (float) ((1 - alpha) * bins[i] + alpha * other.bins[i]);
        }
        return new ColorHistogram(out);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof ColorHistogram h && Arrays.equals(bins, h.bins);
    }

    @Override
    public int hashCode() {
        return Arrays.hashCode(bins);
    }

    @Override
    public String toString() {
        return "ColorHistogram[" + bins.length + " bins]";
    }
}
