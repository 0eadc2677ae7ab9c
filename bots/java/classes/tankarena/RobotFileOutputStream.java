// Robocode 1.9.3.9's net.sf.robocode.host.io.RobotFileOutputStream: every write is checked against the quota; a
// write past it closes the stream and throws an IOException.
package tankarena;

import java.io.FileOutputStream;
import java.io.IOException;

final class RobotFileOutputStream extends FileOutputStream {
    private final RobotFileSystem files;

    RobotFileOutputStream(String fileName, boolean append, RobotFileSystem files) throws IOException {
        super(fileName, append);
        this.files = files;
        try {
            files.addStream(this);
        } catch (SecurityException e) {
            super.close();
            throw e;
        }
    }

    @Override
    public void close() throws IOException {
        files.removeStream(this);
        super.close();
    }

    @Override
    public void write(byte[] b) throws IOException {
        write(b, 0, b.length);
    }

    @Override
    public void write(byte[] b, int off, int len) throws IOException {
        if (len < 0) {
            throw new IndexOutOfBoundsException();
        }
        try {
            files.checkQuota(len);
            super.write(b, off, len);
        } catch (IOException e) {
            closeQuietly();
            throw e;
        }
    }

    @Override
    public void write(int b) throws IOException {
        try {
            files.checkQuota(1);
            super.write(b);
        } catch (IOException e) {
            closeQuietly();
            throw e;
        }
    }

    private void closeQuietly() {
        try {
            close();
        } catch (IOException ignored) {
            // as Robocode: the quota's IOException is the one the robot gets
        }
    }
}
