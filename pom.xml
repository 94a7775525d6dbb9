<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 http://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>org.visitortracker</groupId>
  <artifactId>visitor-tracker</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <name>Visitor Tracker</name>
  <description>Multi-agent (JADE) visitor tracking for open cultural places, scored on MOTChallenge.</description>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <!-- Debian's libopencv-java (OpenCV 4.6); not a Maven Central build, see README. -->
    <opencv.jar>/usr/share/java/opencv.jar</opencv.jar>
    <opencv.libdir>/usr/lib/jni</opencv.libdir>
    <mot.root>${project.basedir}/../shared/mot15/train</mot.root>
    <jade.version>4.3</jade.version>
    <junit.version>5.14.2</junit.version>
  </properties>

  <dependencies>
    <!-- JADE 4.3.3: the only JADE on Maven Central. The agent platform and our distributed engine. -->
    <dependency>
      <groupId>net.sf.ingenias</groupId>
      <artifactId>jade</artifactId>
      <version>${jade.version}</version>
    </dependency>
    <!-- OpenCV Java bindings from Debian (libopencv-java); the native part is loaded from opencv.libdir. -->
    <dependency>
      <groupId>org.opencv</groupId>
      <artifactId>opencv</artifactId>
      <version>4.6.0</version>
      <scope>system</scope>
      <systemPath>${opencv.jar}</systemPath>
    </dependency>
    <!-- Embedded store for visitors, paths, events and runs; no server is started. -->
    <dependency>
      <groupId>com.h2database</groupId>
      <artifactId>h2</artifactId>
      <version>2.3.232</version>
    </dependency>
    <!-- CLI parsing with usage help and typed options: far less error-prone than hand-parsed args. -->
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
      <version>4.7.7</version>
    </dependency>
    <!-- JSON for summary.json, the score command's JSON output and ACL message contents. -->
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
      <version>2.21.4</version>
    </dependency>
    <!-- Small dense matrices (Kalman filter, homography DLT/SVD) without hand-written linear algebra. -->
    <dependency>
      <groupId>org.ejml</groupId>
      <artifactId>ejml-simple</artifactId>
      <version>0.43.1</version>
    </dependency>
    <!-- PNG plots of benchmark figures (threshold sweep, timings), headless. -->
    <dependency>
      <groupId>org.jfree</groupId>
      <artifactId>jfreechart</artifactId>
      <version>1.5.6</version>
    </dependency>
    <!-- Terminal progress bar for benchmark runs. -->
    <dependency>
      <groupId>me.tongfei</groupId>
      <artifactId>progressbar</artifactId>
      <version>0.10.2</version>
    </dependency>

    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <version>${junit.version}</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.13.0</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.2</version>
        <configuration>
          <argLine>-Djava.library.path=${opencv.libdir} -Djava.awt.headless=true -Xmx4g</argLine>
          <environmentVariables>
            <OPENCV_LOG_LEVEL>ERROR</OPENCV_LOG_LEVEL>
            <OPENCV_FFMPEG_LOGLEVEL>-8</OPENCV_FFMPEG_LOGLEVEL>
          </environmentVariables>
          <systemPropertyVariables>
            <mot.root>${mot.root}</mot.root>
            <project.basedir>${project.basedir}</project.basedir>
            <java.util.logging.config.file>${project.basedir}/src/main/resources/quiet-logging.properties</java.util.logging.config.file>
          </systemPropertyVariables>
          <trimStackTrace>true</trimStackTrace>
          <redirectTestOutputToFile>true</redirectTestOutputToFile>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-dependency-plugin</artifactId>
        <version>3.8.1</version>
      </plugin>
    </plugins>
  </build>
  <profiles>
    <!--
      mvn -Pbenchmark verify: the MOT benchmark (docs/benchmark.md) in a forked JVM, written to target/benchmark/.
      Options: -Dmot.root= -Dmot.sequences=A,B -Dmot.detections=video|public -Dthresholds=0.65,0.7
               -Dbench.max-frames=N -Dbench.external=NAME=DIR,... (other trackers' results, scored beside ours);
               -Dbench.timing=true runs the running-time experiment instead.
      Tests are skipped in this profile (it measures; plain `mvn verify` tests).
    -->
    <profile>
      <id>benchmark</id>
      <properties>
        <skipTests>true</skipTests>
        <mot.sequences></mot.sequences>
        <mot.detections></mot.detections>
        <thresholds>0.65,0.7,0.75,0.8,0.9</thresholds>
        <bench.timing>false</bench.timing>
        <bench.out>${project.build.directory}/benchmark</bench.out>
        <bench.max-frames>0</bench.max-frames>
        <bench.config></bench.config>
        <bench.external></bench.external>
        <bench.timing.objects>10,50,100,200,400,700</bench.timing.objects>
        <bench.timing.frames>200</bench.timing.frames>
        <bench.timing.repeats>5</bench.timing.repeats>
        <bench.timing.port>1199</bench.timing.port>
        <bench.timing.fork>true</bench.timing.fork>
        <bench.heap>-Xmx4g</bench.heap>
      </properties>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>exec-maven-plugin</artifactId>
            <version>3.5.0</version>
            <executions>
              <execution>
                <id>benchmark</id>
                <phase>verify</phase>
                <goals>
                  <goal>exec</goal>
                </goals>
                <configuration>
                  <executable>java</executable>
                  <!-- compile scope: the system-scope OpenCV jar is not on the runtime classpath -->
                  <classpathScope>compile</classpathScope>
                  <workingDirectory>${project.basedir}</workingDirectory>
                  <environmentVariables>
                    <OPENCV_LOG_LEVEL>ERROR</OPENCV_LOG_LEVEL>
                    <OPENCV_FFMPEG_LOGLEVEL>-8</OPENCV_FFMPEG_LOGLEVEL>
                  </environmentVariables>
                  <arguments>
                    <argument>${bench.heap}</argument>
                    <argument>-Djava.library.path=${opencv.libdir}</argument>
                    <argument>-Djava.awt.headless=true</argument>
                    <argument>-Djava.util.logging.config.file=${project.basedir}/src/main/resources/quiet-logging.properties</argument>
                    <argument>-Dmot.root=${mot.root}</argument>
                    <argument>-Dmot.sequences=${mot.sequences}</argument>
                    <argument>-Dmot.detections=${mot.detections}</argument>
                    <argument>-Dthresholds=${thresholds}</argument>
                    <argument>-Dbench.out=${bench.out}</argument>
                    <argument>-Dbench.max-frames=${bench.max-frames}</argument>
                    <argument>-Dbench.config=${bench.config}</argument>
                    <argument>-Dbench.external=${bench.external}</argument>
                    <argument>-Dbench.timing=${bench.timing}</argument>
                    <argument>-Dbench.timing.objects=${bench.timing.objects}</argument>
                    <argument>-Dbench.timing.frames=${bench.timing.frames}</argument>
                    <argument>-Dbench.timing.repeats=${bench.timing.repeats}</argument>
                    <argument>-Dbench.timing.port=${bench.timing.port}</argument>
                    <argument>-Dbench.timing.fork=${bench.timing.fork}</argument>
                    <argument>-classpath</argument>
                    <classpath/>
                    <argument>org.visitortracker.bench.BenchmarkMain</argument>
                  </arguments>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
  </profiles>
</project>
