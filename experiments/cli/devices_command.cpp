// devices_command.cpp: `arcbench devices`, the Vulkan devices with their type, driver, float64
// support and limits, and which one is selected by default.
//
// CSV: index,name,type,driver,float64,max_storage_buffer_range,max_workgroup_count_x,selected
#include <iostream>

#include "arcbench/gpu/vulkan_context.hpp"
#include "commands.hpp"

namespace arcbench::cli {

void add_devices_command(CLI::App& app) {
    auto* sub = app.add_subcommand("devices", "List the Vulkan devices (the GPU backend's choices)");
    sub->callback([] {
        const auto devices = gpu::list_devices();
        const gpu::vulkan_context chosen;
        std::cout << "index,name,type,driver,float64,max_storage_buffer_range,max_workgroup_count_x,selected\n";
        for (const auto& d : devices)
            std::cout << d.index << ',' << d.name << ',' << d.type << ',' << d.driver << ',' << (d.float64 ? "yes" : "no") << ','
                      << d.max_storage_buffer_range << ',' << d.max_workgroup_count_x << ','
                      << (d.index == chosen.info().index ? "yes" : "no") << '\n';
    });
}

}  // namespace arcbench::cli
