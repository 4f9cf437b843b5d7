#include "plasma/SoundCardCapture.h"

#include <QAudioDevice>
#include <QAudioFormat>
#include <QAudioSource>
#include <QMediaDevices>

#include <cstring>

SoundCardCapture::SoundCardCapture(QObject* parent) : QObject(parent) {}

SoundCardCapture::~SoundCardCapture() { stop(); }

QString SoundCardCapture::deviceName()
{
    const QAudioDevice device = QMediaDevices::defaultAudioInput();
    return device.isNull() ? QString() : device.description();
}

QString SoundCardCapture::availability()
{
    const QAudioDevice device = QMediaDevices::defaultAudioInput();
    if (device.isNull())
        return tr("No audio capture device on this machine: the sound-card source is not available.");
    const QAudioFormat f = device.preferredFormat();
    return tr("Capture device: %1 (%2 Hz)").arg(device.description()).arg(f.sampleRate());
}

bool SoundCardCapture::start(double fullScale_v, double shunt_ohm, QString* error)
{
    stop();
    const QAudioDevice device = QMediaDevices::defaultAudioInput();
    if (device.isNull()) {
        if (error)
            *error = availability();
        return false;
    }
    QAudioFormat format = device.preferredFormat();
    format.setChannelCount(1);
    // 32-bit integer frames keep a 24-bit interface's resolution; else 16-bit.
    format.setSampleFormat(QAudioFormat::Int32);
    if (!device.isFormatSupported(format))
        format.setSampleFormat(QAudioFormat::Int16);
    if (!device.isFormatSupported(format)) {
        format = device.preferredFormat();
        if (format.sampleFormat() != QAudioFormat::Int16 && format.sampleFormat() != QAudioFormat::Int32) {
            if (error)
                *error = tr("%1 offers no integer sample format").arg(device.description());
            return false;
        }
    }
    channels_ = std::max(1, format.channelCount());
    bytesPerSample_ = format.bytesPerSample();
    verstak::plasma::SignalInfo info;
    info.sample_rate_hz = format.sampleRate();
    info.adc_bits = format.sampleFormat() == QAudioFormat::Int32 ? 24 : 16;
    info.volts_per_count = fullScale_v / std::ldexp(1.0, info.adc_bits - 1);
    info.shunt_ohm = shunt_ohm;
    info.source = "capture: " + device.description().toStdString();
    queue_ = std::make_shared<verstak::plasma::PushSource>(info, std::size_t(info.sample_rate_hz * 4));
    audio_ = new QAudioSource(device, format, this);
    io_ = audio_->start();
    if (!io_ || audio_->error() != QAudio::NoError) {
        if (error)
            *error = tr("%1 could not be opened for capture").arg(device.description());
        stop();
        return false;
    }
    connect(io_, &QIODevice::readyRead, this, &SoundCardCapture::readAvailable);
    return true;
}

void SoundCardCapture::readAvailable()
{
    const QByteArray data = io_->readAll();
    const int frameBytes = bytesPerSample_ * channels_;
    const int frames = int(data.size()) / frameBytes;
    converted_.resize(std::size_t(frames));
    for (int i = 0; i < frames; ++i) {
        const char* p = data.constData() + std::ptrdiff_t(i) * frameBytes; // first channel
        if (bytesPerSample_ == 4) {
            std::int32_t v;
            std::memcpy(&v, p, 4);
            converted_[std::size_t(i)] = v >> 8; // 24-bit counts
        } else {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            converted_[std::size_t(i)] = v;
        }
    }
    queue_->push(converted_.data(), converted_.size());
}

void SoundCardCapture::stop()
{
    if (audio_) {
        audio_->stop();
        delete audio_;
        audio_ = nullptr;
        io_ = nullptr;
    }
    if (queue_)
        queue_->finish();
}
