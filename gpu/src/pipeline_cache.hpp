// pipeline_cache.hpp: the second layer of gpu_batch: the one descriptor set (a storage buffer at
// every binding of batch_contract.h) and pipeline layout that every shader shares, the shader
// modules of the SPIR-V embedded at build time, and the compute pipelines, created once per
// (shader, precision, specialization constants) and kept.  Non-copyable RAII owner.
#pragma once

#include <array>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "arcbench/batch_contract.h"
#include "buffer.hpp"
#include "records.hpp"
#include "shaders_embedded.hpp"

namespace arcbench::gpu {

constexpr std::uint32_t binding_count = ARCBENCH_BINDING_COUNT;

enum class shader { evaluate, arclength, inverse, gauss_legendre };

class pipeline_cache {
public:
    explicit pipeline_cache(const vulkan_context& c) : device_(c.device()) {
        VkDescriptorSetLayoutBinding b[binding_count]{};
        for (std::uint32_t i = 0; i < binding_count; ++i) {
            b[i].binding = i;
            b[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            b[i].descriptorCount = 1;
            b[i].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
        }
        VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        li.bindingCount = binding_count;
        li.pBindings = b;
        check(vkCreateDescriptorSetLayout(device_, &li, nullptr, &set_layout_), "creating a descriptor set layout");
        VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push_constants<double>)};
        VkPipelineLayoutCreateInfo pi{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        pi.setLayoutCount = 1;
        pi.pSetLayouts = &set_layout_;
        pi.pushConstantRangeCount = 1;
        pi.pPushConstantRanges = &range;
        check(vkCreatePipelineLayout(device_, &pi, nullptr, &layout_), "creating a pipeline layout");
        VkDescriptorPoolSize ps{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, binding_count};
        VkDescriptorPoolCreateInfo dp{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        dp.maxSets = 1;
        dp.poolSizeCount = 1;
        dp.pPoolSizes = &ps;
        check(vkCreateDescriptorPool(device_, &dp, nullptr, &pool_), "creating a descriptor pool");
        VkDescriptorSetAllocateInfo da{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        da.descriptorPool = pool_;
        da.descriptorSetCount = 1;
        da.pSetLayouts = &set_layout_;
        check(vkAllocateDescriptorSets(device_, &da, &set_), "allocating a descriptor set");
        dummy_ = std::make_unique<buffer>(c, 16);
    }
    ~pipeline_cache() {
        dummy_.reset();
        for (auto& [k, p] : pipelines_) vkDestroyPipeline(device_, p, nullptr);
        for (auto& [k, m] : modules_) vkDestroyShaderModule(device_, m, nullptr);
        if (pool_) vkDestroyDescriptorPool(device_, pool_, nullptr);
        if (layout_) vkDestroyPipelineLayout(device_, layout_, nullptr);
        if (set_layout_) vkDestroyDescriptorSetLayout(device_, set_layout_, nullptr);
    }
    pipeline_cache(const pipeline_cache&) = delete;
    pipeline_cache& operator=(const pipeline_cache&) = delete;

    VkPipelineLayout layout() const { return layout_; }
    VkDescriptorSet set() const { return set_; }

    // The pipeline of `s` in the given precision, with specialization constants 0, 1, ... = values
    // (ARCBENCH_SPEC_VARIANT, ARCBENCH_SPEC_RULE_POINTS, ARCBENCH_SPEC_RULE_PADDED).
    VkPipeline pipeline(shader s, bool dbl, const std::vector<std::int32_t>& values) {
        const int id = int(s) * 2 + int(dbl);
        const auto key = std::make_pair(id, values);
        if (auto it = pipelines_.find(key); it != pipelines_.end()) return it->second;
        VkShaderModule& module = modules_[id];
        if (!module) {
            const auto& spv = code_of(s, dbl);
            VkShaderModuleCreateInfo si{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
            si.codeSize = spv.size;
            si.pCode = reinterpret_cast<const std::uint32_t*>(spv.data);
            check(vkCreateShaderModule(device_, &si, nullptr, &module), "creating a shader module");
        }
        std::vector<VkSpecializationMapEntry> entries;
        for (std::uint32_t i = 0; i < values.size(); ++i)
            entries.push_back({i, std::uint32_t(i * sizeof(std::int32_t)), sizeof(std::int32_t)});
        VkSpecializationInfo spec{std::uint32_t(entries.size()), entries.data(), values.size() * sizeof(std::int32_t), values.data()};
        VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
        ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, module, "main", &spec};
        ci.layout = layout_;
        VkPipeline p = VK_NULL_HANDLE;
        check(vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &ci, nullptr, &p), "creating a compute pipeline");
        pipelines_[key] = p;
        return p;
    }

    // Points the bindings named at these buffers, and every other binding at a dummy buffer.
    void bind(std::initializer_list<std::pair<std::uint32_t, const buffer*>> named) {
        std::array<const buffer*, binding_count> buffers{};
        for (const auto& [binding, b] : named) buffers[binding] = b;
        VkDescriptorBufferInfo bi[binding_count];
        VkWriteDescriptorSet w[binding_count]{};
        for (std::uint32_t i = 0; i < binding_count; ++i) {
            bi[i] = {(buffers[i] ? buffers[i] : dummy_.get())->handle, 0, VK_WHOLE_SIZE};
            w[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
            w[i].dstSet = set_;
            w[i].dstBinding = i;
            w[i].descriptorCount = 1;
            w[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            w[i].pBufferInfo = &bi[i];
        }
        vkUpdateDescriptorSets(device_, binding_count, w, 0, nullptr);
    }

private:
    static const shaders::spirv& code_of(shader s, bool dbl) {
        switch (s) {
            case shader::evaluate: return dbl ? shaders::evaluate_f64 : shaders::evaluate_f32;
            case shader::arclength: return dbl ? shaders::arclength_f64 : shaders::arclength_f32;
            case shader::inverse: return dbl ? shaders::inverse_f64 : shaders::inverse_f32;
            default: return dbl ? shaders::gauss_legendre_f64 : shaders::gauss_legendre_f32;
        }
    }

    VkDevice device_;
    VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    std::map<std::pair<int, std::vector<std::int32_t>>, VkPipeline> pipelines_;  // (shader, precision; constants)
    std::map<int, VkShaderModule> modules_;
    std::unique_ptr<buffer> dummy_;
};

}  // namespace arcbench::gpu
