package org.visitortracker.core.histogram;

import org.visitortracker.config.ConfigException;
import org.visitortracker.config.Settings;

/**
 * Settings of the histogram agent's core ({@code histogram.*} keys).
 *
 * @param hueBins        bins over OpenCV's hue range 0..180
 * @param saturationBins bins over saturation 0..256
 * @param useMask        count only foreground pixels of the box (the person, not the pavement behind)
 * @param minMaskFraction when fewer than this fraction of the box's pixels are foreground the whole box is used
 *                       (a visitor standing still fades into the background model)
 * @param shrink         fraction of the box width cut from each side before counting (arms and background)
 */
public record HistogramConfig(int hueBins, int saturationBins, boolean useMask, double minMaskFraction, double shrink) {

    public static final String PREFIX = "histogram.";

    public HistogramConfig {
        if (hueBins < 1 || hueBins > 180) throw new ConfigException(PREFIX + "hueBins", hueBins + " is out of range; allowed 1 to 180");
        if (saturationBins < 1 || saturationBins > 256) throw new ConfigException(PREFIX + "saturationBins", saturationBins + " is out of range; allowed 1 to 256");
        if (!(minMaskFraction >= 0 && minMaskFraction <= 1)) throw new ConfigException(PREFIX + "minMaskFraction", minMaskFraction + " is out of range; allowed 0 to 1");
        if (!(shrink >= 0 && shrink <= 0.4)) throw new ConfigException(PREFIX + "shrink", shrink + " is out of range; allowed 0 to 0.4");
    }

    public static HistogramConfig defaults() {
        return from(Settings.empty());
    }

    public static HistogramConfig from(Settings s) {
        return new HistogramConfig(
                s.getInt(PREFIX + "hueBins", 16, 1, 180),
                s.getInt(PREFIX + "saturationBins", 16, 1, 256),
                s.getBoolean(PREFIX + "useMask", true),
                s.getDouble(PREFIX + "minMaskFraction", 0.1, 0, 1),
                s.getDouble(PREFIX + "shrink", 0.1, 0, 0.4));
    }
}
