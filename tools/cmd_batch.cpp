// quadmesh batch: every mesh of a folder remeshed in a child process of its own (a crash or a bad file fails alone), with a summary line per input.
#include "child_process.h"
#include "commands.h"
#include "progress_bar.h"
#include "remesh_settings.h"

#include "remesh/core/errors.h"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace quadmesh {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

struct BatchArgs {
    std::string input_dir, output_dir, format = "obj", executable;
    int jobs = 1;
    double timeout = 0.0;
    bool force = false, quiet = false;
    RemeshSettings method;                  ///< the options of `quadmesh remesh`, handed on to each child
    std::vector<CLI::Option*> method_options;
};

/// One input of the folder and what became of it.
struct Item {
    fs::path input, output;
    Json line;         ///< its summary line, once known
    bool done = false;
};

const std::set<std::string> kInputExtensions = {".obj", ".off", ".ply", ".stl", ".msh", ".vtk", ".inp"};
const std::set<std::string> kOutputFormats = {"obj", "off", "ply", "glb", "gltf", "msh", "vtk"};

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

/// The meshes of the folder (by extension, not recursive), sorted by name.
std::vector<fs::path> list_inputs(const fs::path& dir)
{
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw remesh::IoError(dir.string() + ": not a folder");
    std::vector<fs::path> inputs;
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        if (e.is_regular_file() && kInputExtensions.count(lower(e.path().extension().string())))
            inputs.push_back(e.path());
    std::sort(inputs.begin(), inputs.end());
    return inputs;
}

/// The lines of an earlier summary by the file name of their input (none when there is no readable summary).
std::map<std::string, Json> read_summary(const fs::path& path)
{
    std::map<std::string, Json> lines;
    std::ifstream in(path);
    std::string text;
    while (std::getline(in, text)) {
        Json line = Json::parse(text, nullptr, false);
        if (!line.is_object() || !line.contains("file") || !line["file"].is_string())
            continue;
        const std::string name = fs::path(line["file"].get<std::string>()).filename().string();
        lines[name] = std::move(line);
    }
    return lines;
}

/// Writes the summary lines known so far, in input order, through a temporary file.
void write_summary(const fs::path& path, const std::vector<Item>& items)
{
    const fs::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(tmp);
        for (const Item& item : items)
            if (item.done)
                out << item.line.dump() << "\n";
        if (!out)
            throw remesh::IoError("cannot write " + path.string());
    }
    fs::rename(tmp, path);
}

bool output_is_newer(const Item& item)
{
    std::error_code ec1, ec2;
    const auto out = fs::last_write_time(item.output, ec1), in = fs::last_write_time(item.input, ec2);
    return !ec1 && !ec2 && out > in;
}

/// The summary line of an input whose output is newer: the earlier run's line, marked skipped.
Json skipped_line(const Item& item, const std::map<std::string, Json>& previous)
{
    const auto it = previous.find(item.input.filename().string());
    Json line = it != previous.end() ? it->second : Json{{"file", item.input.string()}, {"output", item.output.string()}};
    line["status"] = "skipped";
    line["message"] = "the output is newer than the input";
    line["wall_s"] = 0.0;
    return line;
}

std::string last_line(const fs::path& path)
{
    std::ifstream in(path);
    std::string line, last;
    while (std::getline(in, line))
        if (line.find_first_not_of(" \t\r") != std::string::npos)
            last = line;
    return last;
}

/// The summary line of a finished child: status, message and, from its --stats file, the Table 1 row and times.
Json finished_line(const Item& item, const ChildExit& exit, const fs::path& stats, const fs::path& log)
{
    std::string status = "ok", message;
    if (exit.timed_out) {
        status = "timeout";
        message = "killed after the --timeout";
    } else if (exit.signal != 0) {
        status = "crashed";
        message = "killed by " + describe_signal(exit.signal);
    } else if (exit.exit_code != 0) {
        status = "failed";
        message = last_line(log);
    }
    Json line = {{"file", item.input.string()}, {"output", item.output.string()}, {"status", status},
                 {"message", message},          {"exit_code", exit.signal ? Json(nullptr) : Json(exit.exit_code)}};
    std::ifstream in(stats);
    const Json row = status == "ok" ? Json::parse(in, nullptr, false) : Json();
    for (const char* key : {"table1", "regions", "delta", "runs", "stages", "total_s", "peak_memory_mb", "repairs"})
        line[key] = row.is_object() && row.contains(key) ? row[key] : Json(nullptr);
    line["wall_s"] = exit.wall_s;
    return line;
}

fs::path self_executable()
{
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec)
        throw remesh::IoError("cannot find the quadmesh executable (/proc/self/exe): " + ec.message());
    return self;
}

/// The command line of the child that remeshes `item`.
std::vector<std::string> child_command(const BatchArgs& args, const Item& item, const fs::path& stats)
{
    std::vector<std::string> argv = {args.executable.empty() ? self_executable().string() : args.executable,
                                     "remesh", item.input.string(), "-o", item.output.string(),
                                     "--stats", stats.string(), "--quiet"};
    const std::vector<std::string> given = given_arguments(args.method_options);
    argv.insert(argv.end(), given.begin(), given.end());
    if (std::find(given.begin(), given.end(), "--threads") == given.end()) {
        // The cores shared among the jobs (the result does not depend on it).
        const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
        argv.push_back("--threads");
        argv.push_back(std::to_string(std::max(1u, cores / static_cast<unsigned>(args.jobs))));
    }
    return argv;
}

/// The items of the folder; two inputs of the same name (a.obj, a.ply) would write one output: the later fails.
std::vector<Item> plan(const BatchArgs& args)
{
    std::vector<Item> items;
    std::map<fs::path, fs::path> claimed;
    for (const fs::path& input : list_inputs(args.input_dir)) {
        Item item{input, fs::path(args.output_dir) / (input.stem().string() + "." + args.format), {}, false};
        const auto [it, fresh] = claimed.emplace(item.output, input);
        if (!fresh) {
            item.done = true;
            item.line = {{"file", input.string()}, {"output", item.output.string()}, {"status", "failed"},
                         {"message", "the same output name as " + it->second.string()}};
        }
        items.push_back(std::move(item));
    }
    return items;
}

class BatchRun {
public:
    BatchRun(const BatchArgs& args, std::vector<Item>& items)
        : args_(args), items_(items), summary_(fs::path(args.output_dir) / "summary.jsonl"),
          work_(fs::path(args.output_dir) / (".quadmesh-batch-" + std::to_string(::getpid()))), bar_(!args.quiet)
    {
    }

    /// Runs the inputs that are not skipped; returns whether every input succeeded.
    bool run()
    {
        const std::map<std::string, Json> previous = read_summary(summary_);
        std::vector<std::size_t> queue;
        for (std::size_t i = 0; i < items_.size(); ++i) {
            if (items_[i].done)
                finish(i);
            else if (!args_.force && output_is_newer(items_[i])) {
                items_[i].line = skipped_line(items_[i], previous);
                finish(i);
            } else
                queue.push_back(i);
        }
        fs::create_directories(work_);
        draw_progress();
        ChildPool pool(args_.jobs, args_.timeout);
        std::size_t next = 0;
        while (next < queue.size() || !pool.empty()) {
            while (next < queue.size() && !pool.full()) {
                const std::size_t i = queue[next++];
                pool.start(i, child_command(args_, items_[i], stats_path(i)), log_path(i).string());
            }
            const auto [i, exit] = pool.wait_one();
            items_[i].line = finished_line(items_[i], exit, stats_path(i), log_path(i));
            finish(i);
        }
        std::error_code ignored;
        fs::remove_all(work_, ignored);
        write_summary(summary_, items_);
        bar_.finish();
        return count("failed") + count("crashed") + count("timeout") == 0;
    }

    std::string totals() const
    {
        std::ostringstream s;
        s << "quadmesh batch: " << items_.size() << " inputs";
        for (const auto& [status, n] : counts_)
            s << ", " << n << " " << status;
        s << "; summary in " << summary_.string();
        return s.str();
    }

private:
    std::size_t count(const std::string& status) const
    {
        const auto it = counts_.find(status);
        return it == counts_.end() ? 0 : it->second;
    }
    void draw_progress()
    {
        if (const remesh::ProgressCallback progress = bar_.callback())
            progress("batch " + std::to_string(finished_) + "/" + std::to_string(items_.size()),
                     items_.empty() ? 1.0 : static_cast<double>(finished_) / static_cast<double>(items_.size()));
    }
    fs::path stats_path(std::size_t i) const { return work_ / (std::to_string(i) + ".json"); }
    fs::path log_path(std::size_t i) const { return work_ / (std::to_string(i) + ".log"); }

    /// Records a finished input: summary, one line on stdout, the progress bar.
    void finish(std::size_t i)
    {
        Item& item = items_[i];
        item.done = true;
        ++finished_;
        const std::string status = item.line["status"].get<std::string>();
        ++counts_[status];
        write_summary(summary_, items_);
        bar_.finish();
        if (!args_.quiet) {
            std::cout << "[" << finished_ << "/" << items_.size() << "] " << item.input.filename().string() << ": "
                      << status;
            const Json& table1 = item.line.contains("table1") ? item.line["table1"] : Json();
            if (table1.is_object())
                std::cout << ", " << table1["output_faces"] << " faces";
            if (!item.line.value("message", "").empty())
                std::cout << ": " << item.line["message"].get<std::string>();
            std::cout << std::endl;
        }
        draw_progress();
    }

    const BatchArgs& args_;
    std::vector<Item>& items_;
    fs::path summary_, work_;
    ProgressBar bar_;
    std::size_t finished_ = 0;
    std::map<std::string, std::size_t> counts_;
};

int run_batch(BatchArgs& args)
{
    if (!args.format.empty() && args.format.front() == '.')
        args.format.erase(0, 1);
    args.format = lower(args.format);
    if (!kOutputFormats.count(args.format))
        throw remesh::InvalidInput("--format " + args.format + ": not one of obj off ply glb gltf msh vtk");
    args.method.options(); // refuses a malformed --delta or --fill-holes once, before any child
    std::error_code ec;
    fs::create_directories(args.output_dir, ec);
    if (ec)
        throw remesh::IoError("cannot create " + args.output_dir + ": " + ec.message());
    if (fs::equivalent(args.input_dir, args.output_dir, ec))
        throw remesh::InvalidInput("the output folder must not be the input folder");
    std::vector<Item> items = plan(args);
    BatchRun batch(args, items);
    const bool all_ok = batch.run();
    if (!args.quiet)
        std::cout << batch.totals() << "\n";
    return all_ok ? 0 : 1;
}

} // namespace

Command register_batch(CLI::App& parent)
{
    auto args = std::make_shared<BatchArgs>();
    Command cmd;
    CLI::App* app = parent.add_subcommand(
        "batch", "Remesh every mesh of a folder, each in a process of its own, with a summary line per input");
    app->option_defaults()->always_capture_default();
    app->add_option("folder", args->input_dir, "folder of input meshes (.obj .off .ply .stl .msh .vtk .inp; not recursive)")->required();
    app->add_option("-o,--output", args->output_dir, "output folder: NAME.EXT per input and summary.jsonl")->required();
    app->add_option("--jobs", args->jobs, "inputs remeshed at once (the cores are shared among them)")
        ->check(CLI::Range(1, 1024));
    app->add_option("--format", args->format, "extension of the outputs (obj off ply glb gltf msh vtk)");
    app->add_option("--timeout", args->timeout, "seconds after which an input's process is killed (0 = never)")
        ->check(CLI::NonNegativeNumber);
    app->add_flag("--force", args->force, "remesh every input, also those whose output is newer than the input");
    app->add_option("--exe", args->executable, "the quadmesh executable that remeshes each input (default: this one)");
    app->add_flag("--quiet", args->quiet, "print nothing but errors");
    args->method_options = args->method.add_to(app);
    cmd.app = app;
    cmd.run = [args] { return run_batch(*args); };
    return cmd;
}

} // namespace quadmesh
