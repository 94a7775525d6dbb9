package org.visitortracker.core.histogram;

import org.visitortracker.config.ConfigException;
import org.visitortracker.config.Settings;

/**
 * Settings of the histogram agent's core ({@code histogram.*} keys).
 *
 * @param hueBins        bins over OpenCV's hue range 0..180
 * @param saturationBins bins over saturation 0..256
 * @param useMask        count only foreground pixels of the box (the person, not the pavement behind)
 * @param minMaskFraction when fewer than this fraction of a part's pixels are foreground the whole part is used
 *                       (a visitor standing still fades into the background model)
 * @param shrink         fraction of the box width cut from each side before counting (arms and background)
 * @param parts          1: one histogram of the whole box (the paper); 2: one of the torso and one of the
 *                       legs, concatenated (body-part descriptor, as in SDALF, with a fixed split)
 * @param headFraction   with 2 parts: top fraction of the box left out (head and hair: few pixels, often
 *                       background between the shoulders)
 * @param legsFrom       with 2 parts: row (fraction of the box height from the top) where the legs begin
 */
public record HistogramConfig(int hueBins, int saturationBins, boolean useMask, double minMaskFraction, double shrink,
                              int parts, double headFraction, double legsFrom) {

    public static final String PREFIX = "histogram.";

    public HistogramConfig {
        if (hueBins < 1 || hueBins > 180) throw new ConfigException(PREFIX + "hueBins", hueBins + " is out of range; allowed 1 to 180");
        if (saturationBins < 1 || saturationBins > 256) throw new ConfigException(PREFIX + "saturationBins", saturationBins + " is out of range; allowed 1 to 256");
        if (!(minMaskFraction >= 0 && minMaskFraction <= 1)) throw new ConfigException(PREFIX + "minMaskFraction", minMaskFraction + " is out of range; allowed 0 to 1");
        if (!(shrink >= 0 && shrink <= 0.4)) throw new ConfigException(PREFIX + "shrink", shrink + " is out of range; allowed 0 to 0.4");
        if (parts < 1 || parts > 2) throw new ConfigException(PREFIX + "parts", parts + " is out of range; allowed 1 to 2");
        if (!(headFraction >= 0 && headFraction <= 0.4)) throw new ConfigException(PREFIX + "headFraction", headFraction + " is out of range; allowed 0 to 0.4");
        if (!(legsFrom >= 0.2 && legsFrom <= 0.8)) throw new ConfigException(PREFIX + "legsFrom", legsFrom + " is out of range; allowed 0.2 to 0.8");
        if (parts == 2 && !(legsFrom > headFraction)) throw new ConfigException(PREFIX + "legsFrom", legsFrom + " must be above histogram.headFraction " + headFraction);
    }

    public static HistogramConfig defaults() {
        return from(Settings.empty());
    }

    /** Bins of one part: hue x saturation. */
    public int binsPerPart() {
        return hueBins * saturationBins;
    }

    public static HistogramConfig from(Settings s) {
        return new HistogramConfig(
                s.getInt(PREFIX + "hueBins", 16, 1, 180),
                s.getInt(PREFIX + "saturationBins", 16, 1, 256),
                s.getBoolean(PREFIX + "useMask", true),
                s.getDouble(PREFIX + "minMaskFraction", 0.1, 0, 1),
                s.getDouble(PREFIX + "shrink", 0.1, 0, 0.4),
                s.getInt(PREFIX + "parts", 2, 1, 2),
                s.getDouble(PREFIX + "headFraction", 0.15, 0, 0.4),
                s.getDouble(PREFIX + "legsFrom", 0.5, 0.2, 0.8));
    }
}
