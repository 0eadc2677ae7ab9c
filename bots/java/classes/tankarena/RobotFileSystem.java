// A robot's data directory and its quota for one battle: Robocode 1.9.3.9's RobotFileSystemManager (the quota,
// the open streams) and ThreadManager.createRobotFileStream, line for line where they apply.
package tankarena;

import java.io.File;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.util.ArrayList;
import java.util.List;

import robocode.exception.RobotException;

public final class RobotFileSystem {
    private final File directory;
    private final long maxQuota;
    private final boolean advanced;
    private final List<RobotFileOutputStream> streams = new ArrayList<RobotFileOutputStream>();
    private PrintStream out;
    private long quotaUsed;
    private boolean quotaMessagePrinted;

    /** Counts the files already in {@code directory} against the quota, as Robocode does when a battle starts. */
    public RobotFileSystem(String directory, long maxQuota, boolean advanced) {
        this.directory = new File(directory);
        this.maxQuota = maxQuota;
        this.advanced = advanced;
        File[] dataFiles = this.directory.listFiles();
        if (dataFiles != null) {
            for (File file : dataFiles) {
                quotaUsed += file.length();
            }
        }
    }

    /** This round's robot runs on {@code thread} and prints to {@code out}. */
    public void attach(Thread thread, PrintStream out) {
        this.out = out;
        RobotFiles.attach(thread, this);
    }

    public long getDataQuotaAvailable() {
        return maxQuota - quotaUsed;
    }

    FileOutputStream createRobotFileStream(String fileName, boolean append) throws IOException {
        if (!advanced) {
            throw new RobotException("Only advanced robots could create files");
        }
        File file = new File(fileName);
        File parent = file.getCanonicalFile().getParentFile();
        if (!file.isAbsolute() || parent == null || !parent.equals(directory.getCanonicalFile())) {
            throw new SecurityException("Preventing " + Thread.currentThread().getName() + " from access: "
                    + fileName + ". You may only write files in your own data directory: " + directory);
        }
        if (!directory.exists()) {
            out.println("SYSTEM: Creating a data directory for you.");
            directory.mkdirs();
        }
        long len;
        if (file.exists()) {
            len = file.length();
        } else {
            checkQuota(0);
            len = 0;
        }
        if (!append) {
            quotaUsed -= len;
        }
        return new RobotFileOutputStream(fileName, append, this);
    }

    void addStream(RobotFileOutputStream stream) {
        if (!streams.contains(stream)) {
            if (streams.size() < 5) {
                streams.add(stream);
            } else {
                throw new SecurityException("You may only have 5 streams open at a time.\n Make sure you call "
                        + "close() on your streams when you are finished with them.");
            }
        }
    }

    void removeStream(RobotFileOutputStream stream) {
        streams.remove(stream);
    }

    synchronized void checkQuota(long numBytes) throws IOException {
        if (quotaUsed + numBytes <= maxQuota) {
            quotaUsed += numBytes;
        } else {
            String message = "You have reached your filesystem quota of: " + maxQuota + " bytes.";
            if (!quotaMessagePrinted) {
                out.println("SYSTEM: " + message);
                quotaMessagePrinted = true;
            }
            throw new IOException(message);
        }
    }
}
