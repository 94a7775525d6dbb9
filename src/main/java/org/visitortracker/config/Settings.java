package org.visitortracker.config;

import java.io.IOException;
import java.io.Reader;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Map;
import java.util.Properties;
import java.util.Set;
import java.util.TreeSet;

/**
 * Typed, range-checked access to {@code agents.properties}. Every getter takes the default and
 * the allowed range, so a bad value fails at start naming the key and the range. Keys that were
 * never asked for are reported by {@link #unknownKeys()} (typos are the commonest config error).
 */
public final class Settings {
    private final Properties props;
    private final Set<String> used = new TreeSet<>();

    public Settings(Properties props) {
        this.props = props;
    }

    public static Settings empty() {
        return new Settings(new Properties());
    }

    public static Settings of(Map<String, String> values) {
        Properties p = new Properties();
        p.putAll(values);
        return new Settings(p);
    }

    public static Settings load(Path file) {
        Properties p = new Properties();
        try (Reader r = Files.newBufferedReader(file)) {
            p.load(r);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read config " + file + ": " + e.getMessage(), e);
        }
        return new Settings(p);
    }

    /** A copy with {@code key=value} set (command-line overrides, benchmark sweeps). */
    public Settings with(String key, String value) {
        Properties p = new Properties();
        p.putAll(props);
        p.setProperty(key, value);
        return new Settings(p);
    }

    private String raw(String key) {
        used.add(key);
        String v = props.getProperty(key);
        return v == null ? null : v.strip();
    }

    public double getDouble(String key, double def, double min, double max) {
        String v = raw(key);
        double d;
        if (v == null || v.isEmpty()) {
            return def; // defaults are valid by construction; NaN may mean "not set"
        } else {
            try {
                d = Double.parseDouble(v);
            } catch (NumberFormatException e) {
                throw new ConfigException(key, "'" + v + "' is not a number; allowed " + range(min, max));
            }
        }
        if (!(d >= min && d <= max)) {
            throw new ConfigException(key, d + " is out of range; allowed " + range(min, max));
        }
        return d;
    }

    public int getInt(String key, int def, int min, int max) {
        String v = raw(key);
        int i;
        if (v == null || v.isEmpty()) {
            i = def;
        } else {
            try {
                i = Integer.parseInt(v);
            } catch (NumberFormatException e) {
                throw new ConfigException(key, "'" + v + "' is not a whole number; allowed " + min + " to " + max);
            }
        }
        if (i < min || i > max) {
            throw new ConfigException(key, i + " is out of range; allowed " + min + " to " + max);
        }
        return i;
    }

    public boolean getBoolean(String key, boolean def) {
        String v = raw(key);
        if (v == null || v.isEmpty()) return def;
        return switch (v.toLowerCase(Locale.ROOT)) {
            case "true", "yes", "on" -> true;
            case "false", "no", "off" -> false;
            default -> throw new ConfigException(key, "'" + v + "' is not a boolean; allowed true or false");
        };
    }

    public String getString(String key, String def) {
        String v = raw(key);
        return v == null || v.isEmpty() ? def : v;
    }

    public <E extends Enum<E>> E getEnum(String key, E def) {
        String v = raw(key);
        if (v == null || v.isEmpty()) return def;
        try {
            return Enum.valueOf(def.getDeclaringClass(), v.toUpperCase(Locale.ROOT).replace('-', '_'));
        } catch (IllegalArgumentException e) {
            StringBuilder allowed = new StringBuilder();
            for (E c : def.getDeclaringClass().getEnumConstants()) {
                if (allowed.length() > 0) allowed.append(", ");
                allowed.append(c.name().toLowerCase(Locale.ROOT).replace('_', '-'));
            }
            throw new ConfigException(key, "'" + v + "' is not one of " + allowed);
        }
    }

    /** Keys some component asked for (documented or not). */
    public Set<String> usedKeys() {
        return new TreeSet<>(used);
    }

    /** Keys present in the file that no component asked for. */
    public Set<String> unknownKeys() {
        Set<String> unknown = new TreeSet<>(props.stringPropertyNames());
        unknown.removeAll(used);
        return unknown;
    }

    private static String range(double min, double max) {
        return min + " to " + max;
    }
}
