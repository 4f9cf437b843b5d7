#include "plasma/recording.h"

#include "common/error.h"
#include "common/output.h"

#include <hdf5.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <nlohmann/json.hpp>

namespace verstak::plasma {
namespace {

constexpr const char* kFormat = "verstak-plasma-recording";
constexpr int kVersion = 1;
constexpr unsigned kMetadataReadAttempts = 8;

/// The Debian HDF5 build is not thread-safe: every HDF5 call of the process goes through
/// this lock (writer threads and readers alike).
std::recursive_mutex& hdf5Mutex()
{
    static std::recursive_mutex m;
    return m;
}

void quietHdf5()
{
    static const bool done = [] {
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); // errors are reported by us, with the file
        return true;
    }();
    (void)done;
}

void writeStringAttribute(hid_t object, const char* name, const std::string& value)
{
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, std::max<std::size_t>(1, value.size()));
    H5Tset_strpad(type, H5T_STR_NULLTERM);
    H5Tset_cset(type, H5T_CSET_UTF8);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    std::string padded = value.empty() ? std::string(1, '\0') : value;
    H5Awrite(attr, type, padded.data());
    H5Aclose(attr);
    H5Sclose(space);
    H5Tclose(type);
}

void writeNumberAttribute(hid_t object, const char* name, double value)
{
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(object, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(attr, H5T_NATIVE_DOUBLE, &value);
    H5Aclose(attr);
    H5Sclose(space);
}

std::string utcNow()
{
    const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char buffer[32];
    std::tm tm{};
    gmtime_r(&t, &tm);
    std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buffer;
}

hid_t createTable(hid_t file, const char* name, hsize_t columns, hsize_t chunkRows)
{
    hsize_t dims[2] = {0, columns};
    hsize_t maxdims[2] = {H5S_UNLIMITED, columns};
    hsize_t chunk[2] = {chunkRows, columns};
    const hid_t space = H5Screate_simple(2, dims, maxdims);
    const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(props, 2, chunk);
    const hid_t set = H5Dcreate2(file, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, props, H5P_DEFAULT);
    H5Pclose(props);
    H5Sclose(space);
    return set;
}

/// Append rows to a 2-D table: extend, write the new hyperslab, flush (SWMR readers see it).
bool appendRows(hid_t set, const std::vector<double>& flat, hsize_t columns)
{
    if (flat.empty())
        return true;
    const hid_t space0 = H5Dget_space(set);
    hsize_t dims[2];
    H5Sget_simple_extent_dims(space0, dims, nullptr);
    H5Sclose(space0);
    const hsize_t rows = flat.size() / columns;
    hsize_t newDims[2] = {dims[0] + rows, columns};
    if (H5Dset_extent(set, newDims) < 0)
        return false;
    const hid_t space = H5Dget_space(set);
    hsize_t start[2] = {dims[0], 0};
    hsize_t count[2] = {rows, columns};
    H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr);
    const hid_t memory = H5Screate_simple(2, count, nullptr);
    const herr_t status = H5Dwrite(set, H5T_NATIVE_DOUBLE, memory, space, H5P_DEFAULT, flat.data());
    H5Sclose(memory);
    H5Sclose(space);
    return status >= 0 && H5Dflush(set) >= 0;
}

} // namespace

// ---- writer -----------------------------------------------------------------------------

struct RecordingWriter::Impl
{
    hid_t file = -1, signal = -1, records = -1, events = -1;
    hid_t fileType = -1;
    hsize_t recordColumns = 3;
    std::vector<std::int32_t> pending; // the chunk in flight (writer thread)
};

RecordingWriter::RecordingWriter(const std::string& path, RecordingHeader header, std::size_t maxQueuedSamples)
    : path_(path), header_(std::move(header)), impl_(new Impl)
{
    const double rate = header_.signal.sample_rate_hz;
    chunk_ = header_.chunkSamples;
    if (chunk_ == 0) {
        chunk_ = 4096;
        while (chunk_ < 0.1 * rate && chunk_ < (std::size_t(1) << 20))
            chunk_ *= 2;
    }
    header_.chunkSamples = chunk_;
    // Two seconds of samples (at least 16 chunks) may wait for the disk.
    maxQueued_ = maxQueuedSamples ? maxQueuedSamples : std::max<std::size_t>(16 * chunk_, std::size_t(2.0 * rate));
    std::lock_guard<std::recursive_mutex> lock(hdf5Mutex());
    quietHdf5();
    const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_libver_bounds(access, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST); // SWMR needs the 1.10 format
    impl_->file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
    H5Pclose(access);
    if (impl_->file < 0) {
        delete impl_;
        throw std::runtime_error(path + ": cannot create the HDF5 recording");
    }
    Impl& d = *impl_;
    writeStringAttribute(d.file, "format", kFormat);
    writeNumberAttribute(d.file, "version", kVersion);
    writeStringAttribute(d.file, "created_utc", utcNow());
    writeStringAttribute(d.file, "study", header_.studyJson);
    writeStringAttribute(d.file, "state_names", nlohmann::json(header_.stateNames).dump());
    writeStringAttribute(d.file, "feature_names", nlohmann::json(header_.featureNames).dump());
    writeNumberAttribute(d.file, "chunk_samples", double(chunk_));
    d.fileType = header_.signal.adc_bits <= 16 ? H5T_STD_I16LE : H5T_STD_I32LE;
    hsize_t dims[1] = {0}, maxdims[1] = {H5S_UNLIMITED}, chunk[1] = {chunk_};
    const hid_t space = H5Screate_simple(1, dims, maxdims);
    const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(props, 1, chunk);
    d.signal = H5Dcreate2(d.file, "signal", d.fileType, space, H5P_DEFAULT, props, H5P_DEFAULT);
    H5Pclose(props);
    H5Sclose(space);
    const SignalInfo& s = header_.signal;
    writeNumberAttribute(d.signal, "sample_rate_hz", s.sample_rate_hz);
    writeNumberAttribute(d.signal, "adc_bits", s.adc_bits);
    writeNumberAttribute(d.signal, "volts_per_count", s.volts_per_count);
    writeNumberAttribute(d.signal, "shunt_ohm", s.shunt_ohm);
    writeNumberAttribute(d.signal, "ma_per_count", s.maPerCount());
    writeStringAttribute(d.signal, "unit", "count");
    writeStringAttribute(d.signal, "source", s.source);
    d.recordColumns = 3 + header_.featureNames.size();
    d.records = createTable(d.file, "records", d.recordColumns, 64);
    d.events = createTable(d.file, "events", 3, 64);
    if (d.signal < 0 || d.records < 0 || d.events < 0 || H5Fstart_swmr_write(d.file) < 0) {
        H5Fclose(d.file);
        delete impl_;
        throw std::runtime_error(path + ": cannot set up the HDF5 recording for SWMR writing");
    }
    d.pending.reserve(chunk_);
    thread_ = std::thread([this] { run(); });
}

RecordingWriter::~RecordingWriter() { close(); }

bool RecordingWriter::append(const std::int32_t* samples, std::size_t n)
{
    std::lock_guard<std::mutex> lock(mutex_);
    if (closing_ || !error_.empty() || queuedSamples_ + n > maxQueued_) {
        dropped_ += n;
        return false;
    }
    samples_.emplace_back(samples, samples + n);
    queuedSamples_ += n;
    wake_.notify_one();
    return true;
}

void RecordingWriter::appendRecord(double start_s, double end_s, int state, const std::vector<double>& features)
{
    std::vector<double> row = {start_s, end_s, double(state)};
    row.insert(row.end(), features.begin(), features.end());
    row.resize(impl_->recordColumns, std::nan(""));
    std::lock_guard<std::mutex> lock(mutex_);
    records_.push_back(std::move(row));
    wake_.notify_one();
}

void RecordingWriter::appendEvent(double time_s, int from, int to)
{
    std::lock_guard<std::mutex> lock(mutex_);
    events_.push_back({time_s, double(from), double(to)});
    wake_.notify_one();
}

std::string RecordingWriter::error() const
{
    std::lock_guard<std::mutex> lock(mutex_);
    return error_;
}

void RecordingWriter::run()
{
    Impl& d = *impl_;
    auto writeSignal = [&](const std::int32_t* data, std::size_t n) {
        std::lock_guard<std::recursive_mutex> lock(hdf5Mutex());
        const hid_t space0 = H5Dget_space(d.signal);
        hsize_t dims[1];
        H5Sget_simple_extent_dims(space0, dims, nullptr);
        H5Sclose(space0);
        hsize_t newDims[1] = {dims[0] + n};
        if (H5Dset_extent(d.signal, newDims) < 0)
            return false;
        const hid_t space = H5Dget_space(d.signal);
        hsize_t start[1] = {dims[0]}, count[1] = {n};
        H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr);
        const hid_t memory = H5Screate_simple(1, count, nullptr);
        const herr_t status = H5Dwrite(d.signal, H5T_NATIVE_INT32, memory, space, H5P_DEFAULT, data);
        H5Sclose(memory);
        H5Sclose(space);
        return status >= 0 && H5Dflush(d.signal) >= 0;
    };
    for (;;) {
        std::deque<std::vector<std::int32_t>> blocks;
        std::vector<std::vector<double>> records;
        std::vector<std::array<double, 3>> events;
        bool closing;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return closing_ || !samples_.empty() || !records_.empty() || !events_.empty(); });
            blocks.swap(samples_);
            records.swap(records_);
            events.swap(events_);
            closing = closing_;
        }
        bool ok = true;
        std::size_t taken = 0;
        for (const auto& block : blocks) {
            taken += block.size();
            std::size_t i = 0;
            while (ok && i < block.size()) {
                const std::size_t take = std::min(chunk_ - d.pending.size(), block.size() - i);
                d.pending.insert(d.pending.end(), block.begin() + std::ptrdiff_t(i), block.begin() + std::ptrdiff_t(i + take));
                i += take;
                if (d.pending.size() == chunk_) {
                    ok = writeSignal(d.pending.data(), d.pending.size());
                    if (ok)
                        written_ += d.pending.size();
                    d.pending.clear();
                }
            }
        }
        if (ok && closing && !d.pending.empty()) {
            ok = writeSignal(d.pending.data(), d.pending.size());
            if (ok)
                written_ += d.pending.size();
            d.pending.clear();
        }
        if (ok && !records.empty()) {
            std::vector<double> flat;
            for (const auto& r : records)
                flat.insert(flat.end(), r.begin(), r.end());
            std::lock_guard<std::recursive_mutex> lock(hdf5Mutex());
            ok = appendRows(d.records, flat, d.recordColumns);
        }
        if (ok && !events.empty()) {
            std::vector<double> flat;
            for (const auto& e : events)
                flat.insert(flat.end(), e.begin(), e.end());
            std::lock_guard<std::recursive_mutex> lock(hdf5Mutex());
            ok = appendRows(d.events, flat, 3);
        }
        {
            std::lock_guard<std::mutex> lock(mutex_);
            queuedSamples_ -= taken;
            if (!ok && error_.empty())
                error_ = path_ + ": writing the recording failed (disk full or file removed?)";
            if (closing && samples_.empty() && records_.empty() && events_.empty())
                return;
        }
    }
}

void RecordingWriter::close()
{
    if (closed_)
        return;
    closed_ = true;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        closing_ = true;
        wake_.notify_one();
    }
    if (thread_.joinable())
        thread_.join();
    std::lock_guard<std::recursive_mutex> lock(hdf5Mutex());
    H5Dclose(impl_->signal);
    H5Dclose(impl_->records);
    H5Dclose(impl_->events);
    H5Fclose(impl_->file);
    delete impl_;
    impl_ = nullptr;
}

// ---- reader ----------------------------------------------------------------------------

namespace {

std::string readStringAttribute(hid_t object, const char* name, const std::string& where)
{
    if (H5Aexists(object, name) <= 0)
        throw InputError(where, std::string("attribute ") + name + " is missing");
    const hid_t attr = H5Aopen(object, name, H5P_DEFAULT);
    const hid_t type = H5Aget_type(attr);
    std::string value;
    if (H5Tget_class(type) != H5T_STRING) {
        H5Tclose(type);
        H5Aclose(attr);
        throw InputError(where, std::string("attribute ") + name + " is not a string");
    }
    if (H5Tis_variable_str(type) > 0) {
        char* text = nullptr;
        const hid_t mem = H5Tcopy(H5T_C_S1);
        H5Tset_size(mem, H5T_VARIABLE);
        if (H5Aread(attr, mem, &text) >= 0 && text) {
            value = text;
            H5free_memory(text);
        }
        H5Tclose(mem);
    } else {
        const std::size_t size = H5Tget_size(type);
        if (size > (std::size_t(64) << 20))
            throw InputError(where, std::string("attribute ") + name + " is too large");
        std::string buffer(size, '\0');
        H5Aread(attr, type, buffer.data());
        value = buffer.substr(0, buffer.find('\0'));
    }
    H5Tclose(type);
    H5Aclose(attr);
    return value;
}

double readNumberAttribute(hid_t object, const char* name, const std::string& where)
{
    if (H5Aexists(object, name) <= 0)
        throw InputError(where, std::string("attribute ") + name + " is missing");
    const hid_t attr = H5Aopen(object, name, H5P_DEFAULT);
    const hid_t type = H5Aget_type(attr);
    const hid_t space = H5Aget_space(attr);
    const bool numeric = (H5Tget_class(type) == H5T_FLOAT || H5Tget_class(type) == H5T_INTEGER) && H5Sget_simple_extent_npoints(space) == 1;
    double value = std::nan("");
    if (numeric)
        H5Aread(attr, H5T_NATIVE_DOUBLE, &value);
    H5Sclose(space);
    H5Tclose(type);
    H5Aclose(attr);
    if (!numeric || !std::isfinite(value))
        throw InputError(where, std::string("attribute ") + name + ": expected one finite number");
    return value;
}

std::vector<std::string> jsonStrings(const std::string& text, const std::string& where, const char* name)
{
    try {
        const nlohmann::json j = nlohmann::json::parse(text);
        return j.get<std::vector<std::string>>();
    } catch (const std::exception&) {
        throw InputError(where, std::string("attribute ") + name + ": expected a JSON array of strings");
    }
}

std::vector<double> readTable(hid_t file, const char* name, hsize_t& columns)
{
    columns = 0;
    if (H5Lexists(file, name, H5P_DEFAULT) <= 0)
        return {};
    const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
    if (set < 0)
        return {};
    const hid_t space = H5Dget_space(set);
    hsize_t dims[2] = {0, 0};
    std::vector<double> flat;
    if (H5Sget_simple_extent_ndims(space) == 2) {
        H5Sget_simple_extent_dims(space, dims, nullptr);
        columns = dims[1];
        flat.resize(std::size_t(dims[0] * dims[1]));
        if (!flat.empty() && H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, flat.data()) < 0)
            flat.clear();
    }
    H5Sclose(space);
    H5Dclose(set);
    return flat;
}

} // namespace

Recording::Recording(const std::string& path) : path_(path)
{
    // The same checks readInputFile makes for other inputs, before HDF5 sees the file.
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status))
        throw InputError(path, "no such file");
    if (!std::filesystem::is_regular_file(status))
        throw InputError(path, "not a regular file");
    if (std::filesystem::file_size(path, ec) < 8)
        throw InputError(path, "not an HDF5 file (empty or truncated)");
    std::lock_guard<std::recursive_mutex> lock(hdf5Mutex());
    quietHdf5();
    if (H5Fis_hdf5(path.c_str()) <= 0)
        throw InputError(path, "not an HDF5 file");
    // SWMR read: a file still being written, or left by a killed writer, opens as well.
    // A SWMR reader retries metadata whose checksum fails (a torn read of a live file) with
    // an exponential back-off up to an hour each: on a damaged file that is a hang. A few
    // attempts cover a torn read; a bad checksum after them is damage.
    const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_metadata_read_attempts(access, kMetadataReadAttempts);
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, access);
    H5Pclose(access);
    if (file_ < 0)
        file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file_ < 0)
        throw InputError(path, "cannot be opened as HDF5 (truncated or damaged)");
    try {
        const std::string format = readStringAttribute(file_, "format", path);
        if (format != kFormat)
            throw InputError(path, "format: expected \"" + std::string(kFormat) + "\", found \"" + format.substr(0, 60) + "\"");
        const double version = readNumberAttribute(file_, "version", path);
        // Compared so that NaN fails too, and printed as a double: a damaged file's 3.4e38
        // does not fit an int (scripts/fuzz found that cast).
        if (!(version >= 1 && version <= kVersion && version == std::floor(version)))
            throw InputError(path, "version " + formatNumber(version) + " is not supported (1…" + std::to_string(kVersion) + ")");
        header_.studyJson = readStringAttribute(file_, "study", path);
        header_.stateNames = jsonStrings(readStringAttribute(file_, "state_names", path), path, "state_names");
        header_.featureNames = jsonStrings(readStringAttribute(file_, "feature_names", path), path, "feature_names");
        if (H5Lexists(file_, "signal", H5P_DEFAULT) <= 0)
            throw InputError(path, "dataset /signal is missing");
        signal_ = H5Dopen2(file_, "signal", H5P_DEFAULT);
        if (signal_ < 0)
            throw InputError(path, "/signal cannot be opened (truncated or damaged)");
        const std::string where = path + ": /signal";
        const hid_t type = H5Dget_type(signal_);
        const bool integer = H5Tget_class(type) == H5T_INTEGER && H5Tget_sign(type) == H5T_SGN_2;
        dtypeBytes_ = int(H5Tget_size(type));
        H5Tclose(type);
        if (!integer || (dtypeBytes_ != 2 && dtypeBytes_ != 4))
            throw InputError(where, "expected int16 or int32 samples, found another type");
        const hid_t space = H5Dget_space(signal_);
        if (H5Sget_simple_extent_ndims(space) != 1) {
            H5Sclose(space);
            throw InputError(where, "expected a 1-D dataset");
        }
        hsize_t dims[1];
        H5Sget_simple_extent_dims(space, dims, nullptr);
        H5Sclose(space);
        samples_ = dims[0];
        SignalInfo& s = header_.signal;
        s.sample_rate_hz = readNumberAttribute(signal_, "sample_rate_hz", where);
        if (!(s.sample_rate_hz >= 1 && s.sample_rate_hz <= 100e6))
            throw InputError(where, "sample_rate_hz: expected 1…1e8");
        // Each number is range-checked as a double before any cast (NaN fails the check).
        const double adcBits = readNumberAttribute(signal_, "adc_bits", where);
        if (!(adcBits >= 2 && adcBits <= 32 && adcBits == std::floor(adcBits)))
            throw InputError(where, "adc_bits: expected a whole number 2…32, found " + formatNumber(adcBits));
        s.adc_bits = int(adcBits);
        s.volts_per_count = readNumberAttribute(signal_, "volts_per_count", where);
        s.shunt_ohm = readNumberAttribute(signal_, "shunt_ohm", where);
        if (!(s.volts_per_count > 0 && std::isfinite(s.volts_per_count)) || !(s.shunt_ohm > 0 && std::isfinite(s.shunt_ohm)))
            throw InputError(where, "volts_per_count and shunt_ohm must be finite and above 0");
        s.source = readStringAttribute(signal_, "source", where);
        const double chunkSamples = readNumberAttribute(file_, "chunk_samples", path);
        if (!(chunkSamples >= 0 && chunkSamples <= 1e12))
            throw InputError(path, "chunk_samples: expected 0…1e12, found " + formatNumber(chunkSamples));
        header_.chunkSamples = std::size_t(chunkSamples);
    } catch (...) {
        if (signal_ >= 0)
            H5Dclose(signal_);
        H5Fclose(file_);
        throw;
    }
}

Recording::~Recording()
{
    std::lock_guard<std::recursive_mutex> lock(hdf5Mutex());
    H5Dclose(signal_);
    H5Fclose(file_);
}

std::size_t Recording::read(std::uint64_t offset, std::size_t n, std::int32_t* out) const
{
    if (offset >= samples_)
        return 0;
    n = std::size_t(std::min<std::uint64_t>(n, samples_ - offset));
    if (n == 0)
        return 0;
    std::lock_guard<std::recursive_mutex> lock(hdf5Mutex());
    const hid_t space = H5Dget_space(signal_);
    hsize_t start[1] = {offset}, count[1] = {n};
    H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr);
    const hid_t memory = H5Screate_simple(1, count, nullptr);
    const herr_t status = H5Dread(signal_, H5T_NATIVE_INT32, memory, space, H5P_DEFAULT, out);
    H5Sclose(memory);
    H5Sclose(space);
    if (status < 0)
        throw InputError(path_, "/signal: samples " + std::to_string(offset) + "… cannot be read (truncated or damaged)");
    return n;
}

std::vector<std::vector<double>> Recording::records() const
{
    std::lock_guard<std::recursive_mutex> lock(hdf5Mutex());
    hsize_t columns = 0;
    const std::vector<double> flat = readTable(file_, "records", columns);
    std::vector<std::vector<double>> rows;
    for (std::size_t i = 0; columns && i + columns <= flat.size(); i += columns)
        rows.emplace_back(flat.begin() + std::ptrdiff_t(i), flat.begin() + std::ptrdiff_t(i + columns));
    return rows;
}

std::vector<std::array<double, 3>> Recording::events() const
{
    std::lock_guard<std::recursive_mutex> lock(hdf5Mutex());
    hsize_t columns = 0;
    const std::vector<double> flat = readTable(file_, "events", columns);
    std::vector<std::array<double, 3>> rows;
    if (columns == 3)
        for (std::size_t i = 0; i + 3 <= flat.size(); i += 3)
            rows.push_back({flat[i], flat[i + 1], flat[i + 2]});
    return rows;
}

ReplaySource::ReplaySource(const std::string& path) : recording_(path)
{
    info_ = recording_.header().signal;
    info_.source = "replay: " + std::filesystem::path(path).filename().string();
}

std::size_t ReplaySource::read(std::int32_t* out, std::size_t max)
{
    const std::size_t n = recording_.read(position_, max, out);
    position_ += n;
    return n;
}

} // namespace verstak::plasma
